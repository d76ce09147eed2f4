// PhotoLayers: where the photo workflow keeps its state in the Document, by convention: the photo
// is the first Photo layer that is not the hair mask (its CameraPhoto::camera is the head
// alignment); the hair mask is a 1-channel Photo layer named "hair mask"; the preview's combined
// hairstyle H_c, the re-projected ponytail curves and the finished strands are Hairstyle layers
// of fixed names. Strokes belong to a photo by photoIndex, the photo's index among the non-mask
// photo layers.
#pragma once

#include "model/Document.h"

#include <memory>
#include <vector>

namespace hairdig {

struct CameraPhoto;

inline constexpr const char* kHairMaskLayerName = "hair mask";
inline constexpr const char* kCombinedLayerName = "combined hairstyle";
inline constexpr const char* kSketchedExamplesLayerName = "sketched examples";
inline constexpr const char* kSingleViewLayerName = "single-view strands";

bool isHairMaskLayer(const Layer& l);
LayerId photoLayerOf(const Document& doc);   // 0 = none
LayerId hairMaskLayerOf(const Document& doc);
LayerId hairstyleLayerNamed(const Document& doc, const char* name);
int photoIndexOf(const Document& doc, LayerId photo);
std::shared_ptr<const CameraPhoto> cameraPhotoOf(const Document& doc, LayerId id);
// The guide strokes drawn on the photo of that index.
std::vector<Stroke2D> guideStrokesOf(const Document& doc, int photoIndex);

}  // namespace hairdig
