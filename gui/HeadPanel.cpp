#include "gui/HeadPanel.h"

#include "model/commands/SetHeadTransformCommand.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStringList>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace hairdig {

namespace {
constexpr float kDeg = float(M_PI / 180.0);
}

Eigen::Quaternionf rotationFromYawPitchRoll(const Eigen::Vector3f& d) {
  return Eigen::Quaternionf(Eigen::AngleAxisf(d.x() * kDeg, Eigen::Vector3f::UnitY()) *
                            Eigen::AngleAxisf(d.y() * kDeg, Eigen::Vector3f::UnitX()) *
                            Eigen::AngleAxisf(d.z() * kDeg, Eigen::Vector3f::UnitZ()))
      .normalized();
}

Eigen::Vector3f yawPitchRollFromRotation(const Eigen::Quaternionf& q) {
  const Eigen::Matrix3f r = q.normalized().toRotationMatrix();
  // R = Ry(a) Rx(b) Rz(c): r(1,2) = -sin b; r(0,2) = sin a cos b; r(2,2) = cos a cos b;
  // r(1,0) = cos b sin c; r(1,1) = cos b cos c.
  const float b = std::asin(std::clamp(-r(1, 2), -1.f, 1.f));
  float a, c;
  if (std::abs(std::cos(b)) > 1e-5f) {
    a = std::atan2(r(0, 2), r(2, 2));
    c = std::atan2(r(1, 0), r(1, 1));
  } else {
    a = std::atan2(-r(2, 0), r(0, 0));
    c = 0;
  }
  return Eigen::Vector3f(a, b, c) / kDeg;
}

HeadPanel::HeadPanel(Document& doc, Push push, QWidget* parent) : QWidget(parent), doc_(doc), push_(std::move(push)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  info_ = new QLabel(this);
  info_->setWordWrap(true);
  layout->addWidget(info_);
  fit_ = new QPushButton("Fit head to scan", this);
  fit_->setObjectName("fitHeadButton");
  connect(fit_, &QPushButton::clicked, this, &HeadPanel::fitRequested);
  toggle_ = new QToolButton(this);
  toggle_->setObjectName("headPlacementToggle");
  toggle_->setText("Placement");
  toggle_->setCheckable(true);
  toggle_->setChecked(true);
  toggle_->setArrowType(Qt::DownArrow);
  toggle_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  toggle_->setToolTip("Show or fold away the placement spin boxes (move, rotate, scale the head)");
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(fit_, 1);
  buttons->addWidget(toggle_);
  layout->addLayout(buttons);
  quality_ = new QLabel(this);
  quality_->setObjectName("headFitQuality");
  quality_->setWordWrap(true);
  quality_->setTextFormat(Qt::RichText);
  quality_->hide();
  layout->addWidget(quality_);
  connect(toggle_, &QToolButton::toggled, this, [this](bool on) {
    setPlacementExpanded(on);
    emit placementToggled(on);
  });

  // Two columns (moves left, rotations right, scale and reset below) so the panel leaves the
  // column below it room in a 900 px window.
  placement_ = new QWidget(this);
  auto* form = new QGridLayout(placement_);
  form->setContentsMargins(0, 0, 0, 0);
  form->setHorizontalSpacing(6);
  form->setColumnStretch(1, 1);
  form->setColumnStretch(3, 1);
  const char* labels[7] = {"Move X", "Move Y", "Move Z", "Yaw", "Pitch", "Roll", "Scale"};
  const char* tips[7] = {"Translation along x (mm, + = the head's left)", "Translation along y (mm, + = up)",
                         "Translation along z (mm, + = toward the face)", "Rotation about the vertical y axis (degrees)",
                         "Rotation about x: nod (degrees)", "Rotation about z: tilt (degrees)",
                         "Uniform scale of the head (1 = as modelled)"};
  for (int i = 0; i < 7; ++i) {
    auto* s = new QDoubleSpinBox(placement_);
    s->setObjectName(QString("headSpin%1").arg(i));
    s->setToolTip(tips[i]);
    s->setKeyboardTracking(false);
    s->setAccelerated(true);
    if (i < 3) {
      s->setRange(-1000, 1000);
      s->setSingleStep(1.0);
      s->setDecimals(1);
      s->setSuffix(" mm");
    } else if (i < 6) {
      s->setRange(-180, 180);
      s->setSingleStep(1.0);
      s->setDecimals(1);
      s->setSuffix(" °");
      s->setWrapping(true);
    } else {
      s->setRange(0.5, 2.0);
      s->setSingleStep(0.01);
      s->setDecimals(3);
      s->setValue(1.0);
    }
    connect(s, &QDoubleSpinBox::valueChanged, this, [this](double) {
      if (!updating_) pushTransform();
    });
    spins_[std::size_t(i)] = s;
    auto* label = new QLabel(labels[i], placement_);
    label->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    label->setToolTip(tips[i]);
    const int row = i < 6 ? i % 3 : 3, column = i < 3 || i == 6 ? 0 : 2;
    form->addWidget(label, row, column);
    form->addWidget(s, row, column + 1);
  }
  layout->addWidget(placement_);
  reset_ = new QPushButton("Reset", placement_);
  reset_->setToolTip("Reset the placement to the identity transform (undoable)");
  connect(reset_, &QPushButton::clicked, this, [this] {
    const Layer* l = doc_.firstOfKind(LayerKind::Head);
    if (l) push_(std::make_unique<SetHeadTransformCommand>(l->id, SimilarityTransform{}, "Reset head placement"));
  });
  form->addWidget(reset_, 3, 2, 1, 2);
  layout->addStretch(1);

  observer_ = doc_.addObserver([this](const DocumentChange& c) {
    if (c.kind != ChangeKind::LayerDisplayChanged && c.kind != ChangeKind::StrokesChanged) refresh();
  });
  refresh();
}

HeadPanel::~HeadPanel() { doc_.removeObserver(observer_); }

void HeadPanel::refresh() {
  const Layer* l = doc_.firstOfKind(LayerKind::Head);
  auto head = l ? l->get<HeadModel>() : nullptr;
  for (auto* s : spins_) s->setEnabled(head != nullptr);
  reset_->setEnabled(head != nullptr);
  updateInfo();
  updateQuality();
  if (!head) return;
  const SimilarityTransform& t = head->transform;
  const Eigen::Vector3f ypr = yawPitchRollFromRotation(t.rotation);
  const double values[7] = {t.translation.x(), t.translation.y(), t.translation.z(), ypr.x(), ypr.y(), ypr.z(), t.scale};
  updating_ = true;
  for (int i = 0; i < 7; ++i) {
    const QSignalBlocker block(spins_[std::size_t(i)]);
    spins_[std::size_t(i)]->setValue(values[i]);
  }
  updating_ = false;
}

void HeadPanel::setPlacementExpanded(bool expanded) {
  {
    const QSignalBlocker block(toggle_);
    toggle_->setChecked(expanded);
  }
  toggle_->setArrowType(expanded ? Qt::DownArrow : Qt::RightArrow);
  placement_->setVisible(expanded);
  updateInfo();
  updateQuality();
}

bool HeadPanel::placementExpanded() const { return toggle_->isChecked(); }

QString HeadPanel::placementSummary() const {
  const Layer* l = doc_.firstOfKind(LayerKind::Head);
  auto head = l ? l->get<HeadModel>() : nullptr;
  if (!head) return "No head layer.";
  const SimilarityTransform& t = head->transform;
  const Eigen::Vector3f ypr = yawPitchRollFromRotation(t.rotation);
  QStringList parts;
  // Below the spin boxes' resolution (0.1 mm, 0.1 degree, 0.001) a value reads as zero.
  if (t.translation.norm() >= 0.05f) parts << QString("moved %1 mm").arg(double(t.translation.norm()), 0, 'f', 1);
  const char* names[3] = {"yaw", "pitch", "roll"};
  for (int k = 0; k < 3; ++k)
    if (std::abs(ypr[k]) >= 0.05f) parts << QString("%1 %2°").arg(names[k]).arg(double(ypr[k]), 0, 'f', 1);
  if (std::abs(t.scale - 1.f) >= 0.0005f) parts << QString("scale %1").arg(double(t.scale), 0, 'f', 3);
  const QString name = QString("<b>%1</b>").arg(QString::fromStdString(l->name).toHtmlEscaped());
  return parts.isEmpty() ? name + " as modelled (not moved)" : name + ": " + parts.join(", ");
}

void HeadPanel::updateInfo() {
  const Layer* l = doc_.firstOfKind(LayerKind::Head);
  if (!l) info_->setText("No head layer. File > New from example adds the default head.");
  else if (!placementExpanded()) info_->setText(placementSummary());
  else info_->setText(QString("Placing <b>%1</b>. Nudges are undoable (Ctrl+Z).").arg(QString::fromStdString(l->name).toHtmlEscaped()));
}

void HeadPanel::showFitQuality(const HeadFitQuality& quality, const SimilarityTransform& fitted) {
  fitQuality_ = quality;
  fitTransform_ = fitted;
  updateQuality();
  if (!quality.ok() && !placementExpanded()) {
    setPlacementExpanded(true);
    emit placementToggled(true);
  }
}

void HeadPanel::updateQuality() {
  const Layer* l = doc_.firstOfKind(LayerKind::Head);
  auto head = l ? l->get<HeadModel>() : nullptr;
  if (!fitQuality_ || !head) {
    quality_->hide();
    info_->setToolTip({});
    return;
  }
  const HeadFitQuality& q = *fitQuality_;
  QString text = QString("Fit: %1 % of %2 face/neck points within 3 mm, RMS %3 mm, scale %4 (%5–%6), hair inside %7 %.")
                     .arg(100.0 * q.inlierShare, 0, 'f', 0).arg(q.facePoints).arg(double(q.rmsMm), 0, 'f', 2)
                     .arg(double(q.scale), 0, 'f', 3).arg(double(q.minScale), 0, 'f', 2).arg(double(q.maxScale), 0, 'f', 2)
                     .arg(100.0 * q.insideShare, 0, 'f', 1);
  if (!q.ok()) {
    QStringList problems;
    for (const auto& p : q.problems) problems << QString::fromStdString(p).toHtmlEscaped();
    text = QString("<span style='color:#e0a040'><b>The fit looks wrong</b>: %1.</span> Place the head by hand with the "
                   "Placement spin boxes below, or capture with the scanned person's head (hairdig capture --head).<br>%2")
               .arg(problems.join("; "), text);
  }
  const SimilarityTransform& t = head->transform;
  const bool moved = (t.translation - fitTransform_.translation).norm() > 1e-3f || std::abs(t.scale - fitTransform_.scale) > 1e-5f ||
                     t.rotation.angularDistance(fitTransform_.rotation) > 1e-5f;
  if (moved) text += " <i>(placed by hand since the fit)</i>";
  quality_->setText(text);
  quality_->setToolTip(QString::fromStdString(q.summary()));
  info_->setToolTip(QString::fromStdString(q.summary()));
  // A good fit adds no line to the panel (beside the Capture panel it keeps its natural height):
  // its numbers are the summary's tooltip; a doubtful fit's warning shows.
  quality_->setVisible(!q.ok());
}

void HeadPanel::pushTransform() {
  const Layer* l = doc_.firstOfKind(LayerKind::Head);
  if (!l) return;
  SimilarityTransform t;
  t.translation = Eigen::Vector3f(float(spins_[0]->value()), float(spins_[1]->value()), float(spins_[2]->value()));
  t.rotation = rotationFromYawPitchRoll(Eigen::Vector3f(float(spins_[3]->value()), float(spins_[4]->value()),
                                                        float(spins_[5]->value())));
  t.scale = float(spins_[6]->value());
  push_(std::make_unique<SetHeadTransformCommand>(l->id, t, "Nudge head"));
}

}  // namespace hairdig
