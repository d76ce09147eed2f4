// Layer: one dataset of a document (a hairstyle, a point cloud, the head, a photo with its
// camera, a mesh, a field), with its display settings. Data is held as shared_ptr<const T>:
// layers are values, edits replace the pointer, so undo keeps the old pointer and costs nothing.
#pragma once

#include "model/Camera.h"
#include "model/Grid3.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/Photo.h"
#include "model/PointCloud.h"
#include "model/TriangleMesh.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>

namespace hairdig {

// A photo (or a mask) with its camera once aligned. The pixels are shared between the versions
// of the layer, so an alignment step copies a camera, not the image.
struct CameraPhoto {
  CameraPhoto() = default;
  explicit CameraPhoto(Photo p, std::optional<Camera> c = {})
      : image(std::make_shared<const Photo>(std::move(p))), camera(std::move(c)) {}

  std::shared_ptr<const Photo> image;
  std::optional<Camera> camera;

  // The pixels (an empty Photo when there are none).
  const Photo& photo() const;
};

using LayerData = std::variant<std::shared_ptr<const Hairstyle>, std::shared_ptr<const PointCloud>,
                               std::shared_ptr<const HeadModel>, std::shared_ptr<const CameraPhoto>,
                               std::shared_ptr<const TriangleMesh>, std::shared_ptr<const VectorGrid>,
                               std::shared_ptr<const ScalarGrid>, std::shared_ptr<const LabelGrid>>;

enum class LayerKind { Hairstyle, PointCloud, Head, Photo, Mesh, VectorField, ScalarField, LabelField };
const char* layerKindName(LayerKind k);
LayerKind layerKindOf(const LayerData& d);

// What a layer is for in the workflow; the GUI groups and colours by it.
enum class LayerRole { Input, Intermediate, Result };

struct LayerDisplay {
  bool visible = true;
  float opacity = 1.f;
  std::string colorMode = "orientation";   // orientation | solid | cluster | scalar
  Eigen::Vector3f solidColor = Eigen::Vector3f(0.55f, 0.38f, 0.22f);
};

using LayerId = std::uint64_t;

struct Layer {
  LayerId id = 0;
  std::string name;
  LayerRole role = LayerRole::Input;
  LayerData data;
  LayerDisplay display;
  std::string sourcePath;   // file it came from, if any

  LayerKind kind() const { return layerKindOf(data); }
  template <typename T>
  std::shared_ptr<const T> get() const {
    if (auto p = std::get_if<std::shared_ptr<const T>>(&data)) return *p;
    return nullptr;
  }
};

// A layer holding `value` (shared, immutable) with the given role and display.
template <typename T>
Layer makeLayer(std::string name, T value, LayerRole role, bool visible = true, std::string colorMode = "orientation") {
  Layer l;
  l.name = std::move(name);
  l.role = role;
  l.data = std::make_shared<const T>(std::move(value));
  l.display.visible = visible;
  l.display.colorMode = std::move(colorMode);
  return l;
}

}  // namespace hairdig
