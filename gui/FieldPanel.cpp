#include "gui/FieldPanel.h"

#include "algorithms/common/OrientationField.h"
#include "algorithms/common/HairVolume.h"
#include "gui/DocumentScene.h"
#include "gui/FileFormats.h"
#include "gui/JobRunner.h"
#include "gui/WorkspaceHost.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <map>

namespace hairdig {

namespace {

bool isField(LayerKind k) { return k == LayerKind::VectorField || k == LayerKind::ScalarField || k == LayerKind::LabelField; }

template <typename T>
Layer fieldLayer(std::string name, T grid, LayerRole role = LayerRole::Intermediate) {
  Layer l;
  l.name = std::move(name);
  l.role = role;
  l.data = std::make_shared<const T>(std::move(grid));
  return l;
}

float voxelOf(const Layer& l) {
  if (auto g = l.get<VectorGrid>()) return g->voxelSize();
  if (auto g = l.get<ScalarGrid>()) return g->voxelSize();
  if (auto g = l.get<LabelGrid>()) return g->voxelSize();
  return 0.f;
}

Eigen::Vector3i dimsOf(const Layer& l) {
  if (auto g = l.get<VectorGrid>()) return {g->nx(), g->ny(), g->nz()};
  if (auto g = l.get<ScalarGrid>()) return {g->nx(), g->ny(), g->nz()};
  if (auto g = l.get<LabelGrid>()) return {g->nx(), g->ny(), g->nz()};
  return Eigen::Vector3i::Zero();
}

// Keeps the field only within `cells` cells of a cell that received samples (the diffusion fills
// the whole box; far away it says nothing about the hair).
void maskNearSamples(VectorGrid& dir, const ScalarGrid& density, int cells) {
  std::vector<char> near(dir.size(), 0);
  for (int z = 0; z < dir.nz(); ++z)
    for (int y = 0; y < dir.ny(); ++y)
      for (int x = 0; x < dir.nx(); ++x) {
        if (!(density.at(x, y, z) > 0.f)) continue;
        for (int dz = -cells; dz <= cells; ++dz)
          for (int dy = -cells; dy <= cells; ++dy)
            for (int dx = -cells; dx <= cells; ++dx)
              if (dir.inside(x + dx, y + dy, z + dz)) near[dir.index(x + dx, y + dy, z + dz)] = 1;
      }
  for (std::size_t i = 0; i < dir.size(); ++i)
    if (!near[i]) dir.data()[i] = Eigen::Vector3f::Zero();
}

}  // namespace

FieldPanel::FieldPanel(WorkspaceHost& window, QWidget* parent) : QWidget(parent), host_(window) {
  setObjectName("fieldPanel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  auto* form = form_ = new QFormLayout;
  fieldCombo_ = new QComboBox;
  fieldCombo_->setObjectName("fieldLayer");
  axisCombo_ = new QComboBox;
  axisCombo_->setObjectName("fieldAxis");
  axisCombo_->addItems({"x (sagittal)", "y (horizontal)", "z (coronal)"});
  position_ = new QSlider(Qt::Horizontal);
  position_->setObjectName("fieldPosition");
  position_->setRange(0, 1000);
  position_->setValue(500);
  positionLabel_ = new QLabel("-");
  positionLabel_->setMinimumWidth(70);
  auto* posRow = new QHBoxLayout;
  positionRow_ = posRow;
  posRow->addWidget(position_, 1);
  posRow->addWidget(positionLabel_);
  styleCombo_ = new QComboBox;
  styleCombo_->setObjectName("fieldStyle");
  styleCombo_->addItems({"glyphs", "streamlines"});
  stride_ = new QSpinBox;
  stride_->setRange(1, 16);
  stride_->setValue(2);
  stride_->setToolTip("A glyph / streamline seed on every n-th cell of the slice");
  iso_ = new QDoubleSpinBox;
  iso_->setObjectName("fieldIso");
  iso_->setRange(-1000, 1000);
  iso_->setDecimals(2);
  iso_->setSingleStep(0.05);
  iso_->setValue(0.5);
  scalarSlice_ = new QCheckBox("coloured slice instead of iso-surface");
  grid_ = new QLabel;
  grid_->setObjectName("fieldGrid");
  grid_->setToolTip("Cells along x, y, z and the voxel size");
  form->addRow("Field", fieldCombo_);
  form->addRow("Grid", grid_);
  form->addRow("Slice axis", axisCombo_);
  form->addRow("Position", posRow);
  form->addRow("Vectors as", styleCombo_);
  form->addRow("Every n-th cell", stride_);
  form->addRow("Iso level", iso_);
  form->addRow(scalarSlice_);
  layout->addLayout(form);
  info_ = new QLabel("No field layers. Braid > Fields: import a .vdb volume, the scan's orientation field, "
                     "or a hairstyle's occupancy + flow.");
  info_->setWordWrap(true);
  info_->setStyleSheet("color: #9aa3ad;");
  layout->addWidget(info_);
  layout->addStretch(1);

  connect(fieldCombo_, &QComboBox::currentIndexChanged, this, [this](int) { loadSettings(); });
  connect(axisCombo_, &QComboBox::currentIndexChanged, this, [this](int) { apply(); });
  connect(position_, &QSlider::valueChanged, this, [this](int) { apply(); });
  connect(styleCombo_, &QComboBox::currentIndexChanged, this, [this](int) { apply(); });
  connect(stride_, &QSpinBox::valueChanged, this, [this](int) { apply(); });
  connect(iso_, &QDoubleSpinBox::valueChanged, this, [this](double) { apply(); });
  connect(scalarSlice_, &QCheckBox::toggled, this, [this](bool) { apply(); });
  refresh();
}

FieldPanel::~FieldPanel() = default;

LayerId FieldPanel::currentField() const {
  return fieldCombo_->currentIndex() >= 0 ? fieldCombo_->currentData().toULongLong() : 0;
}

void FieldPanel::setCurrentField(LayerId id) {
  const int i = fieldCombo_->findData(QVariant::fromValue<qulonglong>(id));
  if (i >= 0) fieldCombo_->setCurrentIndex(i);
}

namespace {

// What a field holds, in words (the combo shows it after the layer name).
QString fieldKindText(LayerKind kind) {
  switch (kind) {
    case LayerKind::VectorField: return "directions";
    case LayerKind::ScalarField: return "scalar";
    case LayerKind::LabelField: return "labels";
    default: return layerKindName(kind);
  }
}

}  // namespace

void FieldPanel::refresh() {
  const LayerId keep = currentField();
  {
    QSignalBlocker b(fieldCombo_);
    fieldCombo_->clear();
    for (const Layer& l : host_.document().layers())
      if (isField(l.kind()))
        fieldCombo_->addItem(QString("%1 (%2)").arg(QString::fromStdString(l.name), fieldKindText(l.kind())),
                             QVariant::fromValue<qulonglong>(l.id));
    const int i = fieldCombo_->findData(QVariant::fromValue<qulonglong>(keep));
    fieldCombo_->setCurrentIndex(i >= 0 ? i : fieldCombo_->count() - 1);
  }
  info_->setVisible(fieldCombo_->count() == 0);
  form_->setRowVisible(fieldCombo_, fieldCombo_->count() > 0);
  loadSettings();
}

void FieldPanel::loadSettings() {
  const Layer* l = host_.document().find(currentField());
  for (QWidget* w : std::initializer_list<QWidget*>{axisCombo_, position_, styleCombo_, stride_, iso_, scalarSlice_})
    w->setEnabled(l != nullptr);
  const bool vec = l && l->kind() == LayerKind::VectorField, scalar = l && l->kind() == LayerKind::ScalarField;
  form_->setRowVisible(grid_, l != nullptr);
  form_->setRowVisible(axisCombo_, l != nullptr);
  form_->setRowVisible(positionRow_, l != nullptr);
  form_->setRowVisible(styleCombo_, vec);
  form_->setRowVisible(stride_, vec);
  form_->setRowVisible(iso_, scalar);
  form_->setRowVisible(scalarSlice_, scalar);
  if (!l) {
    positionLabel_->setText("-");
    return;
  }
  const FieldViewSettings s = host_.documentScene()->fieldView(l->id);
  loading_ = true;
  axisCombo_->setCurrentIndex(s.axis);
  position_->setValue(int(std::lround(s.position * 1000.f)));
  styleCombo_->setCurrentIndex(s.style == FieldStyle::Glyphs ? 0 : 1);
  stride_->setValue(s.stride);
  iso_->setValue(s.isoLevel);
  scalarSlice_->setChecked(s.scalarSlice);
  loading_ = false;
  const bool slice = !scalar || s.scalarSlice;
  axisCombo_->setEnabled(slice);
  position_->setEnabled(slice);
  const Eigen::Vector3i d = dimsOf(*l);
  grid_->setText(QString("%1 × %2 × %3 cells of %4 mm").arg(d.x()).arg(d.y()).arg(d.z()).arg(double(voxelOf(*l)), 0, 'f', 1));
  const int cell = fieldSliceIndex(d[s.axis], s.position);
  positionLabel_->setText(slice ? QString("cell %1/%2").arg(cell).arg(d[s.axis]) : QString("-"));
}

FieldViewSettings FieldPanel::currentSettings() const {
  FieldViewSettings s = host_.documentScene()->fieldView(currentField());
  s.axis = axisCombo_->currentIndex();
  s.position = float(position_->value()) / 1000.f;
  s.style = styleCombo_->currentIndex() == 1 ? FieldStyle::Streamlines : FieldStyle::Glyphs;
  s.stride = stride_->value();
  s.isoLevel = float(iso_->value());
  s.scalarSlice = scalarSlice_->isChecked();
  return s;
}

void FieldPanel::apply() {
  if (loading_) return;
  const LayerId id = currentField();
  if (!host_.document().find(id)) return;
  host_.documentScene()->setFieldView(id, currentSettings());
  loadSettings();
}

void FieldPanel::setSlice(int axis, float position) {
  loading_ = true;
  axisCombo_->setCurrentIndex(std::clamp(axis, 0, 2));
  position_->setValue(int(std::lround(std::clamp(position, 0.f, 1.f) * 1000.f)));
  loading_ = false;
  apply();
}

void FieldPanel::setVectorStyle(FieldStyle style, int stride) {
  loading_ = true;
  styleCombo_->setCurrentIndex(style == FieldStyle::Glyphs ? 0 : 1);
  stride_->setValue(stride);
  loading_ = false;
  apply();
}

void FieldPanel::setIsoLevel(float level, bool sliceInstead) {
  loading_ = true;
  iso_->setValue(level);
  scalarSlice_->setChecked(sliceInstead);
  loading_ = false;
  apply();
}

// ---------------------------------------------------------------------------------------------
// Field sources

bool FieldPanel::importVolume(const QString& path) {
  auto layers = std::make_shared<std::vector<Layer>>();
  const std::string p = path.toStdString();
  const std::string base = QFileInfo(path).fileName().toStdString();
  return host_.jobs()->start(
      "importing " + QFileInfo(path).fileName(), [layers, p](Progress&) { *layers = readVolumeLayers(p); },
      [this, layers, base] {
        const Eigen::Vector3i dims = dimsOf(layers->front());
        host_.pushLayers(std::move(*layers), "Import volume " + base);
        host_.showMessage(QString("volume imported: %1 x %2 x %3 cells; occupancy as an iso-surface, flow on a slice")
                                .arg(dims.x()).arg(dims.y()).arg(dims.z()));
      });
}

bool FieldPanel::addOrientationFieldOf(LayerId cloudId, float voxelMm) {
  const Layer* l = host_.document().find(cloudId);
  auto cloud = l ? l->get<PointCloud>() : nullptr;
  if (!cloud || !cloud->hasOrientations()) {
    host_.showMessage("the orientation field needs a point cloud with orientations");
    return false;
  }
  auto grid = std::make_shared<VectorGrid>();
  const std::string name = "orientation field of " + l->name;
  return host_.jobs()->start(
      "building the orientation field",
      [cloud, grid, voxelMm](Progress& p) {
        OrientationFieldOptions o;
        o.voxelMm = voxelMm;
        o.directed = false;
        o.paddingMm = 2.f * voxelMm;
        OrientationField f = buildOrientationField(cloud->positions, cloud->orientations, {}, Eigen::AlignedBox3f(), o, p);
        maskNearSamples(f.direction, f.density, 2);
        *grid = std::move(f.direction);
      },
      [this, grid, name] {
        const QString text = QString("%1: %2 x %3 x %4 cells, shown as glyphs on a slice (Fields panel)")
                                 .arg(QString::fromStdString(name)).arg(grid->nx()).arg(grid->ny()).arg(grid->nz());
        host_.pushLayers({fieldLayer(name, std::move(*grid))}, "Add " + name);
        host_.showMessage(text);
      });
}

bool FieldPanel::addVolumeOf(LayerId styleId) {
  const Layer* l = host_.document().find(styleId);
  auto style = l ? l->get<Hairstyle>() : nullptr;
  if (!style) return false;
  auto vol = std::make_shared<HairVolume>();
  const std::string base = l->name;
  return host_.jobs()->start(
      "building the hair volume", [style, vol](Progress& p) { *vol = buildHairVolume(*style, HairVolumeOptions{}, p); },
      [this, vol, base] {
        std::vector<Layer> layers;
        layers.push_back(fieldLayer("occupancy of " + base, vol->occupancy));
        layers.push_back(fieldLayer("flow of " + base, vol->flow));
        host_.pushLayers(std::move(layers), "Add volume of " + base);
        host_.showMessage("hair volume added: occupancy as an iso-surface, flow on a slice (Fields panel)");
      });
}

bool FieldPanel::addLabelGridOf(LayerId cloudId, float voxelMm) {
  const Layer* l = host_.document().find(cloudId);
  auto cloud = l ? l->get<PointCloud>() : nullptr;
  if (!cloud || !cloud->hasLabels() || cloud->empty()) {
    host_.showMessage("the label grid needs a labelled point cloud");
    return false;
  }
  auto grid = std::make_shared<LabelGrid>();
  const std::string name = "label grid of " + l->name;
  return host_.jobs()->start(
      "building the label grid",
      [cloud, grid, voxelMm](Progress&) {
        Eigen::AlignedBox3f box;
        for (const auto& p : cloud->positions) box.extend(p);
        const Eigen::Vector3f origin = box.min() - Eigen::Vector3f::Constant(voxelMm);
        const Eigen::Vector3i n = ((box.max() - origin) / voxelMm).array().ceil().cast<int>() + 2;
        *grid = LabelGrid(n.x(), n.y(), n.z(), origin, voxelMm, -1);
        std::vector<std::map<std::int32_t, int>> votes(grid->size());
        for (std::size_t i = 0; i < cloud->size(); ++i) {
          int x, y, z;
          if (cloud->labels[i] < 0 || !grid->cellOf(cloud->positions[i], x, y, z)) continue;
          ++votes[grid->index(x, y, z)][cloud->labels[i]];
        }
        for (std::size_t c = 0; c < votes.size(); ++c) {
          int best = 0;
          for (const auto& [label, count] : votes[c])
            if (count > best) best = count, grid->data()[c] = label;
        }
      },
      [this, grid, name] {
        host_.pushLayers({fieldLayer(name, std::move(*grid))}, "Add " + name);
        host_.showMessage("label grid added: a coloured slice (Fields panel: axis and position)");
      });
}

}  // namespace hairdig
