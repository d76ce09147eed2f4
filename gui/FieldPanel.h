// FieldPanel: the Fields dock (issue 6 item 7). Chooses a field layer of the document and how it
// is drawn (FieldView.h): slice axis and position (slider), glyphs or streamlines and their
// density for vector fields, the iso level (or a coloured slice) for scalar fields. The settings
// are view state held by DocumentScene per layer (not undoable edits, like the camera). Only the
// rows that apply to the chosen field's kind are shown; without field layers, only how to get one.
// It also makes field layers, each as one undoable edit, on a background job:
//   - Import volume: an OpenVDB file of the volume pipeline (readHairVolumeVdb) -> occupancy
//     (ScalarField, iso-surface) + flow (VectorField);
//   - Orientation field of a point cloud: buildOrientationField from its (undirected)
//     orientations (OrientationField.h, 4 mm voxels);
//   - Volume of a hairstyle: buildHairVolume (occupancy + flow, HairVolume.h);
//   - Label grid of a labelled cloud: the most frequent non-negative label per voxel (e.g. the
//     braid patch labels of Fig. 4.6c as a LabelField).
#pragma once

#include "gui/FieldView.h"
#include "model/Layer.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLayout;
class QLabel;
class QSlider;
class QSpinBox;

namespace hairdig {

class WorkspaceHost;

class FieldPanel : public QWidget {
  Q_OBJECT

 public:
  explicit FieldPanel(WorkspaceHost& window, QWidget* parent = nullptr);
  ~FieldPanel() override;

  LayerId currentField() const;
  void setCurrentField(LayerId id);
  // Apply to the current field (and show in the widgets).
  void setSlice(int axis, float position);
  void setVectorStyle(FieldStyle style, int stride);
  void setIsoLevel(float level, bool sliceInstead = false);
  FieldViewSettings currentSettings() const;

  // Background jobs adding field layers; false when a job runs or the input is missing.
  bool importVolume(const QString& path);
  bool addOrientationFieldOf(LayerId cloud, float voxelMm = 4.f);
  bool addVolumeOf(LayerId hairstyle);
  bool addLabelGridOf(LayerId cloud, float voxelMm = 3.f);

  // Called by the workspace when the document changed.
  void refresh();

 private:
  void loadSettings();
  void apply();

  WorkspaceHost& host_;
  bool loading_ = false;
  QFormLayout* form_ = nullptr;
  QLayout* positionRow_ = nullptr;
  QComboBox* fieldCombo_ = nullptr;
  QComboBox* axisCombo_ = nullptr;
  QSlider* position_ = nullptr;
  QLabel* positionLabel_ = nullptr;
  QComboBox* styleCombo_ = nullptr;
  QSpinBox* stride_ = nullptr;
  QDoubleSpinBox* iso_ = nullptr;
  QCheckBox* scalarSlice_ = nullptr;
  QLabel* info_ = nullptr;
  QLabel* grid_ = nullptr;   // the chosen field's cells and voxel size
};

}  // namespace hairdig
