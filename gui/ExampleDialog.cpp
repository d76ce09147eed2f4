#include "gui/ExampleDialog.h"

#include "algorithms/synth/HairstyleSynthesizer.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace hairdig {

ExampleDialog::ExampleDialog(QWidget* parent, const ExampleSceneOptions& o) : QDialog(parent) {
  setWindowTitle("New from example");
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel("Synthesise a ground-truth hairstyle on the default head and scan it with virtual "
                           "multi-view-stereo cameras (noise, holes, outliers, body points). The scan is the input "
                           "of the chapter 3 capture; the truth stays as a hidden layer for comparison.", this);
  intro->setWordWrap(true);
  layout->addWidget(intro);

  auto* hairBox = new QGroupBox("Hairstyle", this);
  auto* hair = new QFormLayout(hairBox);
  preset_ = new QComboBox(hairBox);
  for (const std::string& p : hairstylePresetNames()) preset_->addItem(QString::fromStdString(p));
  preset_->setCurrentText(QString::fromStdString(o.preset));
  strands_ = new QSpinBox(hairBox);
  strands_->setRange(10, 200000);
  strands_->setSingleStep(500);
  strands_->setValue(o.strands);
  seed_ = new QSpinBox(hairBox);
  seed_->setRange(0, 1000000);
  seed_->setValue(int(o.seed));
  hair->addRow("Preset", preset_);
  hair->addRow("Strands", strands_);
  hair->addRow("Seed", seed_);
  layout->addWidget(hairBox);

  auto* scanBox = new QGroupBox("Virtual scan", this);
  auto* scan = new QFormLayout(scanBox);
  auto dspin = [scanBox](double lo, double hi, double step, double v, const QString& suffix) {
    auto* s = new QDoubleSpinBox(scanBox);
    s->setRange(lo, hi);
    s->setSingleStep(step);
    s->setDecimals(2);
    s->setValue(v);
    s->setSuffix(suffix);
    return s;
  };
  cameras_ = new QSpinBox(scanBox);
  cameras_->setRange(2, 64);
  cameras_->setValue(o.cameras);
  noise_ = dspin(0, 10, 0.1, o.noiseMm, " mm");
  orientationNoise_ = dspin(0, 90, 1, o.orientationNoiseDeg, " °");
  outliers_ = dspin(0, 0.9, 0.05, o.outlierFraction, "");
  holes_ = dspin(0, 0.9, 0.05, o.holeFraction, "");
  spacing_ = dspin(0.3, 10, 0.1, o.spacingMm, " mm");
  scan->addRow("Cameras", cameras_);
  scan->addRow("Position noise σ", noise_);
  scan->addRow("Orientation noise σ", orientationNoise_);
  scan->addRow("Outlier fraction", outliers_);
  scan->addRow("Hole fraction", holes_);
  scan->addRow("Point spacing", spacing_);
  layout->addWidget(scanBox);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons->button(QDialogButtonBox::Ok)->setText("Generate");
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
}

ExampleSceneOptions ExampleDialog::options() const {
  ExampleSceneOptions o;
  o.preset = preset_->currentText().toStdString();
  o.strands = strands_->value();
  o.seed = std::uint64_t(seed_->value());
  o.cameras = cameras_->value();
  o.noiseMm = float(noise_->value());
  o.orientationNoiseDeg = float(orientationNoise_->value());
  o.outlierFraction = float(outliers_->value());
  o.holeFraction = float(holes_->value());
  o.spacingMm = float(spacing_->value());
  return o;
}

}  // namespace hairdig
