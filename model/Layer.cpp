#include "model/Layer.h"

namespace hairdig {

const Photo& CameraPhoto::photo() const {
  static const Photo none;
  return image ? *image : none;
}

const char* layerKindName(LayerKind k) {
  switch (k) {
    case LayerKind::Hairstyle: return "hairstyle";
    case LayerKind::PointCloud: return "point-cloud";
    case LayerKind::Head: return "head";
    case LayerKind::Photo: return "photo";
    case LayerKind::Mesh: return "mesh";
    case LayerKind::VectorField: return "vector-field";
    case LayerKind::ScalarField: return "scalar-field";
    case LayerKind::LabelField: return "label-field";
  }
  return "?";
}

LayerKind layerKindOf(const LayerData& d) { return static_cast<LayerKind>(d.index()); }

}  // namespace hairdig
