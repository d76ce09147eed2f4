#include "gui/DocumentScene.h"

#include "gui/SceneBuilder.h"

#include <vtkActor.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <map>

namespace hairdig {

struct DocumentScene::Impl {
  Document& doc;
  vtkRenderer* renderer;
  std::function<void()> onChanged;
  DocumentSceneOptions options;
  int observer = 0;
  struct Entry {
    LayerData data;                    // keeps borrowed point arrays alive; released after the actor
    vtkSmartPointer<vtkActor> actor;
  };
  std::map<LayerId, Entry> actors;
  std::size_t builds = 0;

  Impl(Document& d, vtkRenderer* r, std::function<void()> cb, DocumentSceneOptions o)
      : doc(d), renderer(r), onChanged(std::move(cb)), options(o) {}

  void changed() {
    if (onChanged) onChanged();
  }

  void drop(LayerId id) {
    auto it = actors.find(id);
    if (it == actors.end()) return;
    renderer->RemoveActor(it->second.actor);
    actors.erase(it);
  }

  // Colours for the layer's current display settings, or nullptr when it keeps the mapper's own.
  vtkSmartPointer<vtkUnsignedCharArray> colorsFor(const Layer& layer) {
    if (auto h = layer.get<Hairstyle>()) return hairstyleColors(*h, layer.display);
    if (auto c = layer.get<PointCloud>()) return pointCloudColors(*c, layer.display);
    return nullptr;
  }

  void applyDisplay(const Layer& layer, vtkActor* a, bool recolor) {
    a->SetVisibility(layer.display.visible);
    a->GetProperty()->SetOpacity(layer.display.opacity);
    if (recolor) {
      if (auto rgb = colorsFor(layer)) {
        auto* poly = vtkPolyData::SafeDownCast(a->GetMapper()->GetInput());
        poly->GetPointData()->SetScalars(rgb);
        poly->Modified();
      }
    }
    if (layer.kind() == LayerKind::Mesh) {
      const auto& c = layer.display.solidColor;
      a->GetProperty()->SetColor(c.x(), c.y(), c.z());
    }
  }

  void build(const Layer& layer) {
    drop(layer.id);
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
        const auto& h = *layer.get<Hairstyle>();
        poly = hairstyleToPolyData(h, true);
        prop->SetLineWidth(options.hairLineWidth);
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
      default:
        return;   // photos and fields: no 3D actor yet
    }
    if (auto rgb = colorsFor(layer)) poly->GetPointData()->SetScalars(rgb);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarVisibility(poly->GetPointData()->GetScalars() != nullptr);
    actor->SetMapper(mapper);
    applyDisplay(layer, actor, false);
    renderer->AddActor(actor);
    actors[layer.id] = Entry{layer.data, actor};
    ++builds;
  }

  void rebuildAll() {
    for (auto& [id, e] : actors) renderer->RemoveActor(e.actor);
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
        if (l && it != actors.end()) applyDisplay(*l, it->second.actor, true);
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
  for (auto& [id, e] : d_->actors) d_->renderer->RemoveActor(e.actor);
}

vtkActor* DocumentScene::actor(LayerId id) const {
  auto it = d_->actors.find(id);
  return it == d_->actors.end() ? nullptr : it->second.actor.Get();
}

std::size_t DocumentScene::actorCount() const { return d_->actors.size(); }
std::size_t DocumentScene::buildCount() const { return d_->builds; }

}  // namespace hairdig
