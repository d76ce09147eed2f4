#include "gui/StatusReadouts.h"

#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QToolButton>

namespace hairdig {

namespace {

// The viewport's readout: the last frame's time, and while the camera moves with a strand subset
// drawn, which share of the strands it shows.
QString frameTimeText(double ms, std::size_t stride, bool software) {
  const QString time = ms >= 1000 ? QString("%1 s").arg(ms / 1000, 0, 'f', 1) : QString("%1 ms").arg(qRound(ms));
  if (stride > 1) return QString("moving: 1 in %1 strands drawn, %2").arg(stride).arg(time);
  return QString("last frame %1%2").arg(time, software ? " (software OpenGL)" : "");
}

}  // namespace

StatusReadouts::StatusReadouts(QStatusBar* bar) : QObject(bar) {
  message_ = new QLabel(bar);
  message_->setObjectName("statusMessage");
  progress_ = new QProgressBar(bar);
  progress_->setRange(0, 100);
  progress_->setMaximumWidth(200);
  progress_->setTextVisible(true);
  progress_->hide();
  cancel_ = new QToolButton(bar);
  cancel_->setObjectName("cancelButton");
  cancel_->setText("Cancel");
  cancel_->setToolTip("Stop the running job; the document stays as it was");
  cancel_->hide();
  connect(cancel_, &QToolButton::clicked, this, &StatusReadouts::cancelRequested);
  counts_ = new QLabel(bar);
  frame_ = new QLabel(bar);
  frame_->setObjectName("frameTime");
  frame_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  frame_->setMinimumWidth(frame_->fontMetrics().horizontalAdvance(frameTimeText(9999, 1, true)) + 8);
  frame_->setToolTip("How long the 3-D view took to draw its last frame (VTK render and copy to the window). "
                     "While the camera moves, large hairstyles draw a strand subset so that navigation stays "
                     "fluid; the full style is drawn when the camera stops.");
  bar->addWidget(message_, 1);
  bar->addWidget(progress_);
  bar->addWidget(cancel_);
  bar->addPermanentWidget(counts_);
  bar->addPermanentWidget(frame_);
}

void StatusReadouts::setMessage(const QString& text) { message_->setText(text); }
QString StatusReadouts::message() const { return message_->text(); }
void StatusReadouts::setCounts(const QString& text) { counts_->setText(text); }
QString StatusReadouts::counts() const { return counts_->text(); }

void StatusReadouts::setJobRunning(bool running) {
  if (running) progress_->setValue(0);
  progress_->setVisible(running);
  cancel_->setVisible(running);
}

void StatusReadouts::setProgress(int percent) { progress_->setValue(percent); }

void StatusReadouts::setFrameTime(double ms, std::size_t stride, bool software) {
  frame_->setText(frameTimeText(ms, stride, software));
}

}  // namespace hairdig
