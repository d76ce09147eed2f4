// StatusReadouts: the window's status bar: the message (the running job's stage, the last
// result), while a job runs its progress bar and Cancel, and permanently the visible layers'
// counts and the 3-D view's last frame time (with the share of strands drawn while the camera
// moves on a large hairstyle).
#pragma once

#include <QObject>
#include <QString>

#include <cstddef>

class QLabel;
class QProgressBar;
class QStatusBar;
class QToolButton;

namespace hairdig {

class StatusReadouts : public QObject {
  Q_OBJECT

 public:
  explicit StatusReadouts(QStatusBar* bar);

  void setMessage(const QString& text);
  QString message() const;
  void setCounts(const QString& text);
  QString counts() const;
  // Shows (0 %) or hides the progress bar and Cancel.
  void setJobRunning(bool running);
  void setProgress(int percent);
  void setFrameTime(double ms, std::size_t stride, bool software);

 signals:
  void cancelRequested();

 private:
  QLabel* message_ = nullptr;
  QLabel* counts_ = nullptr;
  QLabel* frame_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_ = nullptr;
};

}  // namespace hairdig
