// ExampleDialog: File > New from example: the preset chooser and scan settings of an
// ExampleScene (synthetic hairstyle on the default head + virtual scan).
#pragma once

#include "gui/ExampleScene.h"

#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace hairdig {

class ExampleDialog : public QDialog {
  Q_OBJECT

 public:
  explicit ExampleDialog(QWidget* parent = nullptr, const ExampleSceneOptions& initial = {});
  ExampleSceneOptions options() const;

 private:
  QComboBox* preset_ = nullptr;
  QSpinBox* strands_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QSpinBox* cameras_ = nullptr;
  QDoubleSpinBox* noise_ = nullptr;
  QDoubleSpinBox* orientationNoise_ = nullptr;
  QDoubleSpinBox* outliers_ = nullptr;
  QDoubleSpinBox* holes_ = nullptr;
  QDoubleSpinBox* spacing_ = nullptr;
};

}  // namespace hairdig
