#include "gui/Autosaver.h"

#include "io/ProjectIO.h"
#include "model/Document.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QRegularExpression>
#include <QtConcurrent/QtConcurrentRun>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <unistd.h>

namespace hairdig {

namespace {

bool processAlive(qint64 pid) {
  if (pid <= 0) return false;
  if (pid == qint64(::getpid())) return true;
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

// A copy of the document's layers (shared data), strokes, pipeline and title, without observers.
std::shared_ptr<Document> snapshot(const Document& doc) {
  auto s = std::make_shared<Document>();
  for (const Layer& l : doc.layers()) s->insertLayer(l);
  s->setStrokes(doc.strokes());
  s->setPipeline(doc.pipeline());
  s->title = doc.title;
  return s;
}

}  // namespace

struct Autosaver::Write {
  QFutureWatcher<QString> watcher;   // result: error message, empty on success
};

Autosaver::Autosaver(Document& doc, QString recoveryDir, AutosaveOptions options, QObject* parent)
    : QObject(parent), doc_(doc), dir_(std::move(recoveryDir)), options_(options), write_(std::make_unique<Write>()) {
  QDir().mkpath(dir_);
  path_ = QDir(dir_).filePath(QString("autosave-%1.hairdig").arg(::getpid()));
  connect(&write_->watcher, &QFutureWatcher<QString>::finished, this, [this] {
    const QString err = write_->watcher.result();
    if (err.isEmpty()) {
      ++saves_;
      emit saved(path_);
    } else {
      emit failed(err);
    }
  });
  if (options_.intervalSeconds > 0) {
    timer_.setInterval(options_.intervalSeconds * 1000);
    connect(&timer_, &QTimer::timeout, this, [this] {
      if (pendingEdits_ > 0) saveNow();
    });
    timer_.start();
  }
}

Autosaver::~Autosaver() { waitForWrite(); }

void Autosaver::noteEdit() {
  ++pendingEdits_;
  if (options_.editsPerSave > 0 && pendingEdits_ >= options_.editsPerSave) saveNow();
}

bool Autosaver::saveNow() {
  if (write_->watcher.isRunning()) return false;
  pendingEdits_ = 0;
  std::shared_ptr<Document> snap = snapshot(doc_);
  const std::string path = path_.toStdString();
  write_->watcher.setFuture(QtConcurrent::run([snap, path]() -> QString {
    try {
      saveProject(path, *snap);
      return {};
    } catch (const std::exception& e) {
      return QString::fromUtf8(e.what());
    }
  }));
  return true;
}

void Autosaver::waitForWrite() { write_->watcher.waitForFinished(); }

void Autosaver::discard() {
  waitForWrite();
  pendingEdits_ = 0;
  removeRecoveryFile(path_);
}

QStringList Autosaver::staleRecoveryFiles(const QString& dir) {
  static const QRegularExpression re("^autosave-(\\d+)\\.hairdig$");
  QFileInfoList files = QDir(dir).entryInfoList({"autosave-*.hairdig"}, QDir::Files, QDir::Time);
  QStringList out;
  for (const QFileInfo& f : files) {
    const auto m = re.match(f.fileName());
    if (m.hasMatch() && !processAlive(m.captured(1).toLongLong())) out << f.absoluteFilePath();
  }
  return out;
}

void Autosaver::removeRecoveryFile(const QString& path) {
  std::error_code ec;
  std::filesystem::remove(path.toStdString(), ec);
  std::filesystem::remove_all(projectDataFolder(path.toStdString()), ec);
}

}  // namespace hairdig
