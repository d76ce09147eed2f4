// DocumentScene: keeps one VTK actor per displayable layer of a Document in a renderer.
// It observes the document and rebuilds only the layer a change is about: LayerAdded builds,
// LayerRemoved drops, LayerChanged rebuilds geometry, LayerDisplayChanged updates visibility,
// opacity and colours without rebuilding geometry, Reset rebuilds everything.
// Heads and meshes are lit surfaces, hairstyles polylines, point clouds points; photos and
// fields have no actor yet. Must be used on the GUI thread (the thread that edits the document).
#pragma once

#include "model/Document.h"

#include <functional>
#include <memory>

class vtkRenderer;
class vtkActor;

namespace hairdig {

struct DocumentSceneOptions {
  float hairLineWidth = 1.f;     // polyline width in pixels
  float pointSize = 2.f;         // point-cloud point size in pixels
};

class DocumentScene {
 public:
  // onChanged is called after the actors changed (the viewport should re-render).
  DocumentScene(Document& doc, vtkRenderer* renderer, std::function<void()> onChanged = {},
                DocumentSceneOptions options = {});
  ~DocumentScene();
  DocumentScene(const DocumentScene&) = delete;
  DocumentScene& operator=(const DocumentScene&) = delete;

  // The actor of a layer, or nullptr when it has none.
  vtkActor* actor(LayerId id) const;
  std::size_t actorCount() const;
  // Number of full geometry builds so far (tests check that display changes do not rebuild).
  std::size_t buildCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace hairdig
