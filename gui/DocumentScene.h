// DocumentScene: keeps one VTK actor per displayable layer of a Document in a renderer.
// It observes the document and rebuilds only the layer a change is about: LayerAdded builds,
// LayerRemoved drops, LayerChanged rebuilds geometry, LayerDisplayChanged updates visibility,
// opacity and colours without rebuilding geometry, Reset rebuilds everything.
// Heads and meshes are lit surfaces, hairstyles polylines (guide-like styles of at most
// guideStrandLimit strands, e.g. braid centerlines, drawn guideLineWidth wide), point clouds
// points; fields as FieldView.h draws them (slices, glyphs, streamlines, iso-surfaces) with
// per-layer view settings (setFieldView); photos have no 3-D actor.
// Layers a workspace draws itself (setDrawnElsewhere) get no actor here. While the camera moves (setInteractive(true)), a hairstyle with more
// segments than the interactive budget is drawn as an evenly spread strand subset (sharing the
// full actor's points, colours and property), so orbiting stays fluid on slow renderers.
// Must be used on the GUI thread (the thread that edits the document).
#pragma once

#include "gui/FieldView.h"
#include "model/Document.h"

#include <functional>
#include <memory>

class vtkRenderer;
class vtkActor;

namespace hairdig {

struct DocumentSceneOptions {
  float hairLineWidth = 1.f;     // polyline width in pixels
  float pointSize = 2.f;         // point-cloud point size in pixels
  // Line segments a hairstyle may draw while the camera moves; above it every k-th strand is drawn
  // (0 = always the full style). A desktop GPU draws 2 M segments at well over 30 frames/s.
  std::size_t interactiveSegmentBudget = 2000000;
  std::size_t guideStrandLimit = 64;   // hairstyles with at most this many strands are guides...
  float guideLineWidth = 3.f;          // ...drawn this wide (pixels)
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
  // The strand-subset actor drawn instead while interactive, or nullptr (style within budget).
  vtkActor* interactiveActor(LayerId id) const;
  // Camera moving: draw the subsets instead of over-budget hairstyles.
  void setInteractive(bool on);
  bool isInteractive() const;
  // While interactive: the largest k of the visible hairstyles drawn as every k-th strand (1 = all
  // strands drawn, also when not interactive).
  std::size_t interactiveStrandStride() const;
  void setInteractiveSegmentBudget(std::size_t segments);
  std::size_t actorCount() const;
  // Field layers: slice / style / iso settings (view state, kept per layer id; default-constructed
  // until set). Setting them rebuilds that layer's actor.
  void setFieldView(LayerId id, const FieldViewSettings& settings);
  FieldViewSettings fieldView(LayerId id) const;
  // Layers for which the predicate is true get no actor (a workspace draws them); rebuilds all.
  void setDrawnElsewhere(std::function<bool(const Layer&)> predicate);
  // Number of full geometry builds so far (tests check that display changes do not rebuild).
  std::size_t buildCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace hairdig
