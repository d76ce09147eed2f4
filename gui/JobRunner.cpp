#include "gui/JobRunner.h"

#include "model/Progress.h"

#include <QCoreApplication>
#include <QFutureWatcher>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <atomic>

namespace hairdig {

struct JobRunner::Impl {
  struct Outcome {
    bool ok = false;
    QString message;
  };
  QFutureWatcher<Outcome> watcher;
  std::shared_ptr<CallbackProgress> progress;
  std::function<void()> onSuccess;
  std::function<void(const QString&)> onFailure;
  QString title;
  bool running = false;
};

JobRunner::JobRunner(QObject* parent) : QObject(parent), d_(std::make_unique<Impl>()) {
  connect(&d_->watcher, &QFutureWatcher<Impl::Outcome>::finished, this, [this] {
    const Impl::Outcome r = d_->watcher.result();
    auto success = std::move(d_->onSuccess);
    auto failure = std::move(d_->onFailure);
    d_->onSuccess = {};
    d_->onFailure = {};
    d_->running = false;
    QString message = r.message;
    bool ok = r.ok;
    if (ok && success) {
      try {
        success();
      } catch (const std::exception& e) {
        ok = false;
        message = QString::fromUtf8(e.what());
      }
    }
    if (!ok && failure) failure(message);
    emit finished(ok, message);
  });
}

JobRunner::~JobRunner() {
  if (d_->running) {
    d_->progress->requestCancel();
    d_->watcher.waitForFinished();
  }
}

bool JobRunner::isBusy() const { return d_->running; }
QString JobRunner::title() const { return d_->title; }

bool JobRunner::start(const QString& title, std::function<void(Progress&)> work, std::function<void()> onSuccess,
                      std::function<void(const QString&)> onFailure) {
  if (d_->running) return false;
  d_->running = true;
  d_->title = title;
  d_->onSuccess = std::move(onSuccess);
  d_->onFailure = std::move(onFailure);
  auto lastPercent = std::make_shared<std::atomic<int>>(-1);
  QPointer<JobRunner> self(this);
  d_->progress = std::make_shared<CallbackProgress>([self, lastPercent](double f, const std::string& stage) {
    const int percent = std::clamp(int(f * 100.0), 0, 100);
    if (lastPercent->exchange(percent) == percent) return;
    const QString text = QString::fromStdString(stage);
    QMetaObject::invokeMethod(self, [self, text, percent] {
      if (self && self->d_->running) emit self->progressed(text, percent);
    }, Qt::QueuedConnection);
  });
  emit started(title);
  emit progressed(QString(), 0);
  std::shared_ptr<CallbackProgress> progress = d_->progress;
  d_->watcher.setFuture(QtConcurrent::run([progress, work = std::move(work)]() -> Impl::Outcome {
    Impl::Outcome r;
    try {
      work(*progress);
      r.ok = true;
    } catch (const CancelledError&) {
      r.message = "cancelled";
    } catch (const std::exception& e) {
      r.message = QString::fromUtf8(e.what());
    }
    return r;
  }));
  return true;
}

void JobRunner::cancel() {
  if (d_->running) d_->progress->requestCancel();
}

void JobRunner::abandon() {
  if (!d_->running) return;
  d_->onSuccess = {};
  d_->onFailure = {};
  d_->progress->requestCancel();
  d_->watcher.waitForFinished();
}

void JobRunner::waitForFinished() {
  if (!d_->running) return;
  d_->watcher.waitForFinished();
  // Deliver the watcher's finished signal (queued from the worker) so the callbacks run now.
  while (d_->running) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
}

}  // namespace hairdig
