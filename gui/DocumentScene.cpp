#include "gui/DocumentScene.h"

#include "gui/SceneBuilder.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkUnsignedCharArray.h>

#include <map>

namespace hairdig {

namespace {

vtkSmartPointer<vtkPolyDataMapper> makeMapper(vtkPolyData* poly) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  mapper->SetScalarModeToUsePointData();
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarVisibility(poly->GetPointData()->GetScalars() != nullptr);
  return mapper;
}

vtkPolyData* polyOf(vtkActor* a) { return vtkPolyData::SafeDownCast(a->GetMapper()->GetInput()); }

// Every k-th line of `full`, sharing its points and point data (no copy of either).
vtkSmartPointer<vtkPolyData> everyKthLine(vtkPolyData* full, vtkIdType k) {
  vtkCellArray* lines = full->GetLines();
  auto off = vtkSmartPointer<vtkTypeInt32Array>::New();
  auto con = vtkSmartPointer<vtkTypeInt32Array>::New();
  off->InsertNextValue(0);
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); c += k) {
    lines->GetCellAtId(c, n, ids);
    for (vtkIdType i = 0; i < n; ++i) con->InsertNextValue(std::int32_t(ids[i]));
    off->InsertNextValue(std::int32_t(con->GetNumberOfValues()));
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(off, con);
  auto lod = vtkSmartPointer<vtkPolyData>::New();
  lod->SetPoints(full->GetPoints());
  lod->GetPointData()->SetScalars(full->GetPointData()->GetScalars());
  lod->SetLines(cells);
  return lod;
}

}  // namespace

struct DocumentScene::Impl {
  Document& doc;
  vtkRenderer* renderer;
  std::function<void()> onChanged;
  DocumentSceneOptions options;
  int observer = 0;
  struct Entry {
    LayerData data;                    // keeps borrowed point arrays alive; released after the actors
    vtkSmartPointer<vtkActor> actor;
    vtkSmartPointer<vtkActor> lod;     // hairstyles over the segment budget: a strand subset
    std::size_t lodStride = 1;         // the subset is every lodStride-th strand
  };
  std::map<LayerId, Entry> actors;
  std::map<LayerId, FieldViewSettings> fieldViews;
  std::function<bool(const Layer&)> drawnElsewhere;
  std::size_t builds = 0;
  bool interactive = false;

  Impl(Document& d, vtkRenderer* r, std::function<void()> cb, DocumentSceneOptions o)
      : doc(d), renderer(r), onChanged(std::move(cb)), options(o) {}

  void changed() {
    if (onChanged) onChanged();
  }

  void removeActors(Entry& e) {
    renderer->RemoveActor(e.actor);
    if (e.lod) renderer->RemoveActor(e.lod);
  }

  void drop(LayerId id) {
    auto it = actors.find(id);
    if (it == actors.end()) return;
    removeActors(it->second);
    actors.erase(it);
  }

  // Colours for the layer's current display settings, or nullptr when it keeps the mapper's own.
  vtkSmartPointer<vtkUnsignedCharArray> colorsFor(const Layer& layer) {
    if (auto h = layer.get<Hairstyle>()) return hairstyleColors(*h, layer.display);
    if (auto c = layer.get<PointCloud>()) return pointCloudColors(*c, layer.display);
    return nullptr;
  }

  void updateVisibility(const Layer& layer, Entry& e) {
    const bool useLod = interactive && e.lod;
    e.actor->SetVisibility(layer.display.visible && !useLod);
    if (e.lod) e.lod->SetVisibility(layer.display.visible && useLod);
  }

  void applyDisplay(const Layer& layer, Entry& e, bool recolor) {
    updateVisibility(layer, e);
    e.actor->GetProperty()->SetOpacity(layer.display.opacity);   // shared with the LOD actor
    if (recolor) {
      if (auto rgb = colorsFor(layer)) {
        for (vtkActor* a : {e.actor.Get(), e.lod.Get()}) {
          if (!a) continue;
          polyOf(a)->GetPointData()->SetScalars(rgb);
          polyOf(a)->Modified();
        }
      }
    }
    if (layer.kind() == LayerKind::Mesh || layer.kind() == LayerKind::ScalarField) {
      const auto& c = layer.display.solidColor;
      e.actor->GetProperty()->SetColor(c.x(), c.y(), c.z());
    }
  }

  void buildLod(Entry& e) {
    if (e.lod) renderer->RemoveActor(e.lod);
    e.lod = nullptr;
    e.lodStride = 1;
    vtkPolyData* full = polyOf(e.actor);
    const vtkIdType lines = full->GetNumberOfLines();
    const vtkIdType segments = full->GetLines()->GetNumberOfConnectivityIds() - lines;
    const auto budget = vtkIdType(options.interactiveSegmentBudget);
    if (lines == 0 || budget <= 0 || segments <= budget) return;
    const vtkIdType k = (segments + budget - 1) / budget;
    e.lod = vtkSmartPointer<vtkActor>::New();
    e.lod->SetMapper(makeMapper(everyKthLine(full, k)));
    e.lodStride = std::size_t(k);
    e.lod->SetProperty(e.actor->GetProperty());
    e.lod->SetVisibility(false);
    renderer->AddActor(e.lod);
  }

  FieldViewSettings viewOf(LayerId id) const {
    auto it = fieldViews.find(id);
    return it == fieldViews.end() ? FieldViewSettings{} : it->second;
  }

  void build(const Layer& layer) {
    drop(layer.id);
    if (drawnElsewhere && drawnElsewhere(layer)) return;
    vtkSmartPointer<vtkPolyData> poly;
    auto actor = vtkSmartPointer<vtkActor>::New();
    vtkProperty* prop = actor->GetProperty();
    switch (layer.kind()) {
      case LayerKind::Head: {
        poly = headToPolyData(*layer.get<HeadModel>());
        prop->SetInterpolationToPhong();
        prop->SetAmbient(0.12);
        prop->SetDiffuse(0.85);
        prop->SetSpecular(0.12);
        prop->SetSpecularPower(18.0);
        break;
      }
      case LayerKind::Mesh: {
        poly = meshToPolyData(*layer.get<TriangleMesh>());
        prop->SetInterpolationToPhong();
        prop->SetSpecular(0.2);
        prop->SetSpecularPower(20.0);
        break;
      }
      case LayerKind::Hairstyle: {
        const auto& style = *layer.get<Hairstyle>();
        poly = hairstyleToPolyData(style, true);
        const bool guide = style.strandCount() > 0 && style.strandCount() <= options.guideStrandLimit;
        prop->SetLineWidth(guide ? options.guideLineWidth : options.hairLineWidth);
        prop->LightingOff();   // lines have no normals; the colour is the data
        break;
      }
      case LayerKind::PointCloud: {
        poly = pointCloudToPolyData(*layer.get<PointCloud>());
        prop->SetPointSize(options.pointSize);
        prop->SetRepresentationToPoints();
        prop->LightingOff();
        break;
      }
      case LayerKind::VectorField: {
        poly = vectorFieldPolyData(*layer.get<VectorGrid>(), viewOf(layer.id));
        prop->SetLineWidth(2.f);
        prop->LightingOff();
        break;
      }
      case LayerKind::LabelField: {
        poly = labelFieldPolyData(*layer.get<LabelGrid>(), viewOf(layer.id));
        prop->LightingOff();
        prop->SetLineWidth(1.5f);
        break;
      }
      case LayerKind::ScalarField: {
        const FieldViewSettings fv = viewOf(layer.id);
        poly = scalarFieldPolyData(*layer.get<ScalarGrid>(), fv);
        if (fv.scalarSlice) {
          prop->LightingOff();
          prop->SetLineWidth(1.5f);
        } else {
          prop->SetInterpolationToPhong();
          prop->SetSpecular(0.15);
          prop->SetSpecularPower(20.0);
        }
        break;
      }
      default:
        return;   // photos: no 3D actor
    }
    if (auto rgb = colorsFor(layer)) poly->GetPointData()->SetScalars(rgb);
    actor->SetMapper(makeMapper(poly));
    renderer->AddActor(actor);
    Entry& e = actors[layer.id];
    e = Entry{layer.data, actor, nullptr};
    if (layer.kind() == LayerKind::Hairstyle) buildLod(e);
    applyDisplay(layer, e, false);
    ++builds;
  }

  void rebuildAll() {
    for (auto& [id, e] : actors) removeActors(e);
    actors.clear();
    for (const auto& l : doc.layers()) build(l);
  }

  void onChange(const DocumentChange& c) {
    switch (c.kind) {
      case ChangeKind::LayerAdded:
      case ChangeKind::LayerChanged:
        if (const Layer* l = doc.find(c.layer)) build(*l);
        break;
      case ChangeKind::LayerRemoved:
        drop(c.layer);
        break;
      case ChangeKind::LayerDisplayChanged: {
        const Layer* l = doc.find(c.layer);
        auto it = actors.find(c.layer);
        if (l && it != actors.end()) applyDisplay(*l, it->second, true);
        break;
      }
      case ChangeKind::Reset:
        rebuildAll();
        break;
      case ChangeKind::StrokesChanged:
        return;
    }
    changed();
  }
};

DocumentScene::DocumentScene(Document& doc, vtkRenderer* renderer, std::function<void()> onChanged,
                             DocumentSceneOptions options)
    : d_(std::make_unique<Impl>(doc, renderer, std::move(onChanged), options)) {
  d_->observer = doc.addObserver([impl = d_.get()](const DocumentChange& c) { impl->onChange(c); });
  d_->rebuildAll();
}

DocumentScene::~DocumentScene() {
  d_->doc.removeObserver(d_->observer);
  for (auto& [id, e] : d_->actors) d_->removeActors(e);
}

vtkActor* DocumentScene::actor(LayerId id) const {
  auto it = d_->actors.find(id);
  return it == d_->actors.end() ? nullptr : it->second.actor.Get();
}

vtkActor* DocumentScene::interactiveActor(LayerId id) const {
  auto it = d_->actors.find(id);
  return it == d_->actors.end() ? nullptr : it->second.lod.Get();
}

void DocumentScene::setFieldView(LayerId id, const FieldViewSettings& settings) {
  d_->fieldViews[id] = settings;
  if (const Layer* l = d_->doc.find(id)) {
    d_->build(*l);
    d_->changed();
  }
}

FieldViewSettings DocumentScene::fieldView(LayerId id) const { return d_->viewOf(id); }

void DocumentScene::setDrawnElsewhere(std::function<bool(const Layer&)> predicate) {
  d_->drawnElsewhere = std::move(predicate);
  d_->rebuildAll();
  d_->changed();
}

std::size_t DocumentScene::actorCount() const { return d_->actors.size(); }
std::size_t DocumentScene::buildCount() const { return d_->builds; }

void DocumentScene::setInteractive(bool on) {
  if (d_->interactive == on) return;
  d_->interactive = on;
  bool any = false;
  for (auto& [id, e] : d_->actors) {
    if (!e.lod) continue;
    if (const Layer* l = d_->doc.find(id)) d_->updateVisibility(*l, e);
    any = true;
  }
  if (any) d_->changed();
}

bool DocumentScene::isInteractive() const { return d_->interactive; }

std::size_t DocumentScene::interactiveStrandStride() const {
  std::size_t stride = 1;
  if (!d_->interactive) return stride;
  for (const auto& [id, e] : d_->actors)
    if (e.lod && e.lod->GetVisibility()) stride = std::max(stride, e.lodStride);
  return stride;
}

void DocumentScene::setInteractiveSegmentBudget(std::size_t segments) {
  if (d_->options.interactiveSegmentBudget == segments) return;
  d_->options.interactiveSegmentBudget = segments;
  for (auto& [id, e] : d_->actors) {
    const Layer* l = d_->doc.find(id);
    if (!l || l->kind() != LayerKind::Hairstyle) continue;
    d_->buildLod(e);
    d_->updateVisibility(*l, e);
  }
}

}  // namespace hairdig
