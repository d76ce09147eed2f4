#include "gui/PhotoLayers.h"

#include "model/Photo.h"

#include <cstring>

namespace hairdig {

bool isHairMaskLayer(const Layer& l) {
  auto p = l.get<CameraPhoto>();
  return p && p->photo().channels == 1 && l.name == kHairMaskLayerName;
}

LayerId photoLayerOf(const Document& doc) {
  for (const Layer& l : doc.layers())
    if (l.kind() == LayerKind::Photo && !isHairMaskLayer(l)) return l.id;
  return 0;
}

LayerId hairMaskLayerOf(const Document& doc) {
  for (const Layer& l : doc.layers())
    if (isHairMaskLayer(l)) return l.id;
  return 0;
}

LayerId hairstyleLayerNamed(const Document& doc, const char* name) {
  const Layer* l = doc.findByName(name);
  return l && l->kind() == LayerKind::Hairstyle ? l->id : 0;
}

int photoIndexOf(const Document& doc, LayerId photo) {
  int k = 0;
  for (const Layer& l : doc.layers()) {
    if (l.kind() != LayerKind::Photo || isHairMaskLayer(l)) continue;
    if (l.id == photo) return k;
    ++k;
  }
  return 0;
}

std::shared_ptr<const CameraPhoto> cameraPhotoOf(const Document& doc, LayerId id) {
  const Layer* l = doc.find(id);
  return l ? l->get<CameraPhoto>() : nullptr;
}

std::vector<Stroke2D> guideStrokesOf(const Document& doc, int photoIndex) {
  std::vector<Stroke2D> guides;
  for (const Stroke2D& s : doc.strokes())
    if (s.photoIndex == photoIndex && s.kind == StrokeKind::Guide) guides.push_back(s);
  return guides;
}

}  // namespace hairdig
