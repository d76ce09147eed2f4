// SyntheticPhotoDialog: Photo > New synthetic photo: which preset hairstyle, how many strands, the
// photo's size, the seed and the view of the portrait rendered on the default head (chapter 5
// input with a known truth).
#pragma once

#include "gui/PhotoModeling.h"

#include <QDialog>

class QComboBox;
class QSpinBox;

namespace hairdig {

class SyntheticPhotoDialog : public QDialog {
  Q_OBJECT

 public:
  explicit SyntheticPhotoDialog(const SyntheticPhotoOptions& start, QWidget* parent = nullptr);
  SyntheticPhotoOptions options() const;

 private:
  QComboBox* preset_ = nullptr;
  QSpinBox* strands_ = nullptr;
  QSpinBox* size_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QComboBox* view_ = nullptr;
};

}  // namespace hairdig
