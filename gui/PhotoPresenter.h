// PhotoPresenter: the photo workflow's view side. It shows the state the PhotoWorkspace (the
// controller) keeps, and never edits the document: the photo and the hair mask on the canvas, the
// standard head's wireframe through the current (or dragged) alignment, the combined hairstyle
// projected with the points behind the head left out, the strokes and their Strokes panel entries
// with the panel's status line, the 2-D orientation map (computed on a background job when its
// overlay is on), and the Photo panel's texts and buttons. It caches what is costly to redo: the
// photo as a QImage, the head's depth map per camera, the wireframe, the orientation image.
#pragma once

#include "gui/PhotoModeling.h"

#include <QImage>

#include <cstdint>
#include <memory>
#include <utility>

namespace hairdig {

class PhotoWorkspace;
struct CameraPhoto;
struct HeadDepthMap;
struct HeadModel;

class PhotoPresenter {
 public:
  explicit PhotoPresenter(PhotoWorkspace& workspace);

  void refresh();              // everything below
  void refreshHead();
  void refreshStrands();
  void refreshStrokes();
  void refreshOrientation();   // starts the map's job when its overlay is on and it is out of date
  void updateActions();

 private:
  PhotoWorkspace& ws_;
  const CameraPhoto* shownPhoto_ = nullptr;
  const CameraPhoto* shownMask_ = nullptr;
  QImage photoImage_;
  std::uint64_t depthKey_ = 0;
  std::shared_ptr<const HeadDepthMap> headDepth_;
  const HeadModel* wireframeHead_ = nullptr;
  HeadWireframe wireframe_;
  std::pair<const void*, const void*> orientationKey_{nullptr, nullptr};
  QImage orientationImage_;
  bool orientationRunning_ = false;
};

}  // namespace hairdig
