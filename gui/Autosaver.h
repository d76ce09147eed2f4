// Autosaver: crash recovery. Every intervalSeconds (when there are unsaved edits) or after
// editsPerSave edits, the document is written as a project (io/ProjectIO, atomic: temporary files
// + rename) to "<recoveryDir>/autosave-<pid>.hairdig" (+ its ".d" folder). A snapshot of the
// layers (shared, immutable data) is taken on the GUI thread and written on a worker thread. The
// file is removed on a clean exit, so a recovery file whose process no longer runs means the last
// session crashed: staleRecoveryFiles() finds those at start-up for the offer to restore.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <memory>

namespace hairdig {

class Document;

struct AutosaveOptions {
  int intervalSeconds = 60;   // save this often while there are unsaved edits (0 = never by time)
  int editsPerSave = 20;      // or after this many edits (0 = never by count)
};

class Autosaver : public QObject {
  Q_OBJECT

 public:
  Autosaver(Document& doc, QString recoveryDir, AutosaveOptions options = {}, QObject* parent = nullptr);
  ~Autosaver() override;   // waits for a write in flight; does not remove the file (see discard)

  QString recoveryPath() const { return path_; }
  // Call after every edit (undo/redo included).
  void noteEdit();
  // Forgets the edits counted so far (a new, loaded or just saved document).
  void resetEdits() { pendingEdits_ = 0; }
  // Writes now (asynchronously); returns false when there is nothing to write or a write runs.
  bool saveNow();
  // Blocks until a write in flight is done.
  void waitForWrite();
  // Removes this session's recovery file (clean exit, or after a successful explicit save).
  void discard();
  int savesDone() const { return saves_; }

  // Recovery files in dir left by sessions that are no longer running, newest first.
  static QStringList staleRecoveryFiles(const QString& dir);
  // Removes a recovery project and its side folder.
  static void removeRecoveryFile(const QString& path);

 signals:
  void saved(const QString& path);
  void failed(const QString& message);

 private:
  Document& doc_;
  QString dir_, path_;
  AutosaveOptions options_;
  QTimer timer_;
  int pendingEdits_ = 0;
  int saves_ = 0;
  struct Write;
  std::unique_ptr<Write> write_;
};

}  // namespace hairdig
