// HeadPanel: places the head layer (chapter 3 "fit head"): a Fit button (automatic fit of the
// head to the scan, run by MainWindow as a background job) and manual nudge spin boxes for the
// similarity transform world = s R local + t: translation x y z (mm), rotation yaw (about y),
// pitch (about x), roll (about z) in degrees, applied R = Ry(yaw) Rx(pitch) Rz(roll), and uniform
// scale. Every spin-box change is a SetHeadTransformCommand; a run of changes merges into one undo
// step. The panel observes the document and shows the current head's transform. The spin boxes
// fold away behind a "Placement" toggle (workspaces that do not place the head show the panel
// folded: a one-line summary of the placement and the Fit button, whole rows only).
// After a fit the panel shows its quality (HeadFitter's measures) as the summary line's tooltip;
// a doubtful fit is shown as a warning with its problems and the numbers, and the placement spin
// boxes are opened for placing the head by hand.
#pragma once

#include "algorithms/capture/HeadFitter.h"
#include "model/Command.h"
#include "model/Document.h"
#include "model/HeadModel.h"

#include <QWidget>

#include <array>
#include <functional>
#include <memory>
#include <optional>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QToolButton;
class QWidget;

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
  QToolButton* placementToggle() const { return toggle_; }
  QLabel* infoLabel() const { return info_; }
  QLabel* fitQualityLabel() const { return quality_; }

  // Shows the quality of the fit that placed the head at `fitted`; when it is doubtful, a warning
  // offering manual placement (and the placement spin boxes open). Moving the head afterwards
  // marks the shown quality as that of the fit, not of the current placement.
  void showFitQuality(const HeadFitQuality& quality, const SimilarityTransform& fitted);

  // Shows (true) or folds away (false) the placement spin boxes; no signal.
  void setPlacementExpanded(bool expanded);
  bool placementExpanded() const;
  // The one-line text of the folded panel: "<b>default head</b>: moved 0.7 mm, scale 0.997".
  QString placementSummary() const;

 signals:
  void fitRequested();
  // The user opened or folded the placement spin boxes with the toggle.
  void placementToggled(bool expanded);

 private:
  void refresh();
  void updateInfo();
  void updateQuality();
  void pushTransform();

  Document& doc_;
  Push push_;
  int observer_ = 0;
  QPushButton* fit_ = nullptr;
  QPushButton* reset_ = nullptr;
  QLabel* info_ = nullptr;
  QLabel* quality_ = nullptr;
  std::optional<HeadFitQuality> fitQuality_;
  SimilarityTransform fitTransform_;
  QToolButton* toggle_ = nullptr;
  QWidget* placement_ = nullptr;   // the spin boxes and Reset
  std::array<QDoubleSpinBox*, 7> spins_{};
  bool updating_ = false;
};

}  // namespace hairdig
