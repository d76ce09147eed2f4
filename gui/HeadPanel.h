// HeadPanel: places the head layer (chapter 3 "fit head"): a Fit button (automatic fit of the
// head to the scan, run by MainWindow as a background job) and manual nudge spin boxes for the
// similarity transform world = s R local + t: translation x y z (mm), rotation yaw (about y),
// pitch (about x), roll (about z) in degrees, applied R = Ry(yaw) Rx(pitch) Rz(roll), and uniform
// scale. Every spin-box change is a SetHeadTransformCommand; a run of changes merges into one undo
// step. The panel observes the document and shows the current head's transform.
#pragma once

#include "model/Command.h"
#include "model/Document.h"
#include "model/HeadModel.h"

#include <QWidget>

#include <array>
#include <functional>
#include <memory>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace hairdig {

// Rotation from yaw, pitch, roll (degrees) as documented above, and back (angles in (-180, 180]).
Eigen::Quaternionf rotationFromYawPitchRoll(const Eigen::Vector3f& degrees);
Eigen::Vector3f yawPitchRollFromRotation(const Eigen::Quaternionf& q);

class HeadPanel : public QWidget {
  Q_OBJECT

 public:
  using Push = std::function<void(std::unique_ptr<Command>)>;
  HeadPanel(Document& doc, Push push, QWidget* parent = nullptr);
  ~HeadPanel() override;

  QPushButton* fitButton() const { return fit_; }
  // 0 tx, 1 ty, 2 tz, 3 yaw, 4 pitch, 5 roll, 6 scale.
  QDoubleSpinBox* spinBox(int i) const { return spins_[std::size_t(i)]; }

 signals:
  void fitRequested();

 private:
  void refresh();
  void pushTransform();

  Document& doc_;
  Push push_;
  int observer_ = 0;
  QPushButton* fit_ = nullptr;
  QPushButton* reset_ = nullptr;
  QLabel* info_ = nullptr;
  std::array<QDoubleSpinBox*, 7> spins_{};
  bool updating_ = false;
};

}  // namespace hairdig
