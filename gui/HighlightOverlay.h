// HighlightOverlay: transient 3-D markers drawn over the document's actors, owned by the view and
// never part of the Document: the picked strand or point, the cover strands of a chosen vote mode
// and the transformed example strand. Each overlay has a key; setting a key replaces its geometry.
// Lines are drawn wide, unlit, in a flat colour, with a polygon offset toward the camera so they
// stay visible on top of the hair they coincide with.
#pragma once

#include "model/Hairstyle.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

class vtkRenderer;

namespace hairdig {

class HighlightOverlay {
 public:
  explicit HighlightOverlay(vtkRenderer* renderer);
  ~HighlightOverlay();
  HighlightOverlay(const HighlightOverlay&) = delete;
  HighlightOverlay& operator=(const HighlightOverlay&) = delete;

  void setStrands(const std::string& key, const Hairstyle& strands, const Eigen::Vector3f& rgb, float lineWidth = 3.f);
  void setPoints(const std::string& key, const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& rgb,
                 float pointSize = 9.f);
  void clear(const std::string& key);
  void clearAll();
  bool has(const std::string& key) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> d_;
};

}  // namespace hairdig
