#include "gui/SyntheticPhotoDialog.h"

#include "algorithms/synth/HairstyleSynthesizer.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QPushButton>
#include <QSpinBox>

namespace hairdig {

SyntheticPhotoDialog::SyntheticPhotoDialog(const SyntheticPhotoOptions& start, QWidget* parent) : QDialog(parent) {
  setWindowTitle("New synthetic photo");
  auto* form = new QFormLayout(this);
  preset_ = new QComboBox;
  for (const std::string& n : hairstylePresetNames()) preset_->addItem(QString::fromStdString(n));
  preset_->setCurrentText(QString::fromStdString(start.preset));
  strands_ = new QSpinBox;
  strands_->setRange(200, 50000);
  strands_->setSingleStep(500);
  strands_->setValue(start.strands);
  size_ = new QSpinBox;
  size_->setRange(128, 2048);
  size_->setSingleStep(128);
  size_->setValue(start.size);
  size_->setSuffix(" px");
  seed_ = new QSpinBox;
  seed_->setRange(1, 1000000);
  seed_->setValue(int(start.seed));
  view_ = new QComboBox;
  for (const char* v : {"front", "three-quarter", "right", "left", "back"}) view_->addItem(v);
  form->addRow("Hairstyle", preset_);
  form->addRow("Strands", strands_);
  form->addRow("Photo size", size_);
  form->addRow("Seed", seed_);
  form->addRow("View", view_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  buttons->button(QDialogButtonBox::Ok)->setText("Render");
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

SyntheticPhotoOptions SyntheticPhotoDialog::options() const {
  SyntheticPhotoOptions o;
  o.preset = preset_->currentText().toStdString();
  o.strands = strands_->value();
  o.size = size_->value();
  o.seed = std::uint64_t(seed_->value());
  o.view = view_->currentText().toStdString();
  return o;
}

}  // namespace hairdig
