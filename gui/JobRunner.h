// JobRunner: one long job at a time off the GUI thread (QtConcurrent), with progress, stage text
// and cancellation through model/Progress.h's CallbackProgress. The work function runs on a pool
// thread and must only compute (it never touches the Document); onSuccess runs afterwards on the
// GUI thread and applies the result, so a cancelled or failed job leaves the document as it was.
// Progress reports are coalesced to at most one queued update per percent.
#pragma once

#include <QObject>
#include <QString>

#include <functional>
#include <memory>

namespace hairdig {

class Progress;

class JobRunner : public QObject {
  Q_OBJECT

 public:
  explicit JobRunner(QObject* parent = nullptr);
  ~JobRunner() override;   // cancels and waits for a running job

  bool isBusy() const;
  QString title() const;
  // Starts `work` unless a job runs (then returns false). onSuccess / onFailure (message; "cancelled"
  // after Cancel) run on the GUI thread.
  bool start(const QString& title, std::function<void(Progress&)> work, std::function<void()> onSuccess,
             std::function<void(const QString&)> onFailure = {});
  // Asks the running job to stop at its next cancellation poll.
  void cancel();
  // Blocks until the running job ended and its callbacks ran (tests).
  void waitForFinished();
  // Shutdown: cancels, waits for the worker and drops the callbacks without running them.
  void abandon();

 signals:
  void started(const QString& title);
  void progressed(const QString& stage, int percent);
  // ok = false on failure or cancellation; message says why.
  void finished(bool ok, const QString& message);

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace hairdig
