#include "gui/HighlightOverlay.h"

#include "gui/SceneBuilder.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <map>

namespace hairdig {

struct HighlightOverlay::Impl {
  vtkRenderer* renderer;
  std::map<std::string, vtkSmartPointer<vtkActor>> actors;

  void put(const std::string& key, vtkSmartPointer<vtkPolyData> poly, const Eigen::Vector3f& rgb, float width,
           bool points) {
    auto it = actors.find(key);
    if (it != actors.end()) renderer->RemoveActor(it->second);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    mapper->ScalarVisibilityOff();
    mapper->SetResolveCoincidentTopologyToPolygonOffset();
    mapper->SetRelativeCoincidentTopologyLineOffsetParameters(0, -66000);
    mapper->SetRelativeCoincidentTopologyPointOffsetParameter(-66000);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->PickableOff();
    vtkProperty* p = actor->GetProperty();
    p->LightingOff();
    p->SetColor(rgb.x(), rgb.y(), rgb.z());
    if (points) {
      p->SetRepresentationToPoints();
      p->SetPointSize(width);
      p->RenderPointsAsSpheresOn();
    } else {
      p->SetLineWidth(width);
    }
    renderer->AddActor(actor);
    actors[key] = actor;
  }
};

HighlightOverlay::HighlightOverlay(vtkRenderer* renderer) : d_(std::make_unique<Impl>()) { d_->renderer = renderer; }

HighlightOverlay::~HighlightOverlay() { clearAll(); }

void HighlightOverlay::setStrands(const std::string& key, const Hairstyle& strands, const Eigen::Vector3f& rgb,
                                  float lineWidth) {
  d_->put(key, hairstyleToPolyData(strands), rgb, lineWidth, false);
}

void HighlightOverlay::setPoints(const std::string& key, const std::vector<Eigen::Vector3f>& points,
                                 const Eigen::Vector3f& rgb, float pointSize) {
  PointCloud c;
  c.positions = points;
  d_->put(key, pointCloudToPolyData(c), rgb, pointSize, true);
}

void HighlightOverlay::clear(const std::string& key) {
  auto it = d_->actors.find(key);
  if (it == d_->actors.end()) return;
  d_->renderer->RemoveActor(it->second);
  d_->actors.erase(it);
}

void HighlightOverlay::clearAll() {
  for (auto& [k, a] : d_->actors) d_->renderer->RemoveActor(a);
  d_->actors.clear();
}

bool HighlightOverlay::has(const std::string& key) const { return d_->actors.count(key) != 0; }

}  // namespace hairdig
