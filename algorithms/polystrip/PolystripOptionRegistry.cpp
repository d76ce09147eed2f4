#include "algorithms/polystrip/PolystripOptionRegistry.h"

#include "algorithms/common/OptionRegistry.h"
#include "algorithms/polystrip/PolystripExport.h"
#include "algorithms/polystrip/PolystripPatching.h"
#include "algorithms/polystrip/Polystrips.h"

namespace hairdig {
namespace {

using R = OptionRange;
using Section = OptionRegistry::Section;

void registerStrips(OptionRegistry& r, PolystripOptions& o) {
  Section s(r, "strips");
  r.add("samples", o.samples, R::between(2, 10000), "vertices along a strip (rows)");
  r.add("strandSamples", o.strandSamples, R::between(2, 10000), "points per strand used for the coverage test");
  r.add("initialHalfWidthMm", o.initialHalfWidthMm, R::positive(), "half width of a new strip on each side (mm)");
  r.add("widthStepMm", o.widthStepMm, R::positive(), "expansion step per side (mm)");
  r.add("maxHalfWidthMm", o.maxHalfWidthMm, R::positive(), "cap of each strip side (mm; --max-half-width)");
  r.add("depthToleranceMm", o.depthToleranceMm, R::nonNegative(), "distance from the strip plane along the normal (mm)");
  r.add("maxAngleDeg", o.maxAngleDeg, R::between(0, 180), "tangent deviation from the strip's (degrees)");
  r.add("coverFraction", o.coverFraction, R::fraction(), "share of a strand's points that must lie on the strip");
  r.add("surfaceResolution.x", o.surfaceResolution.x(), R::between(2, 4096), "occupancy grid of the outer hair surface, x");
  r.add("surfaceResolution.y", o.surfaceResolution.y(), R::between(2, 4096), "occupancy grid of the outer hair surface, y");
  r.add("surfaceResolution.z", o.surfaceResolution.z(), R::between(2, 4096), "occupancy grid of the outer hair surface, z");
}

void registerPatch(OptionRegistry& r, PatchOptions& o) {
  Section s(r, "patch");
  r.add("views", o.views, R::between(1, 64), "cameras around the head (half at 20, half at 55 deg elevation; --views)");
  r.add("imageSize", o.imageSize, R::between(16, 4096), "square alpha maps (pixels; --image-size)");
  r.add("cameraDistanceMm", o.cameraDistanceMm, R::positive(), "camera distance from the target (mm)");
  r.add("fovDeg", o.fovDeg, R::between(1, 170), "vertical field of view (degrees)");
  r.add("target.x", o.target.x(), R::any(), "look-at point, x (mm)");
  r.add("target.y", o.target.y(), R::any(), "look-at point, y (mm; the top of the default head)");
  r.add("target.z", o.target.z(), R::any(), "look-at point, z (mm)");
  r.add("errorThreshold", o.errorThreshold, R::fraction(), "binary error map threshold (6.3.5)");
  r.add("k", o.k, R::between(1, 1000), "closest strips considered per blob (6.3.5: 6)");
  r.add("maxIterations", o.maxIterations, R::between(0, 10000), "render / patch rounds");
  r.add("stripsPerIteration", o.stripsPerIteration, R::between(1, 100000), "blobs patched per round (largest first)");
  r.add("minBlobPixels", o.minBlobPixels, R::between(1, 1000000), "smaller blobs are ignored (pixels)");
  r.add("retryWidening", o.retryWidening, R::atLeast(1), "width factor of a patch at a point patched before");
  r.add("samples", o.samples, R::between(2, 10000), "rows of a patch strip");
}

void registerAtlas(OptionRegistry& r, PolystripAtlasOptions& o) {
  Section s(r, "atlas");
  r.add("narrowWidthMm", o.widthBinsMm[0], R::positive(), "width categories: narrow below this (mm) ...");
  r.add("mediumWidthMm", o.widthBinsMm[1], R::positive(), "... medium below this, wide from it (mm)");
  r.add("shortLengthMm", o.lengthBinsMm[0], R::positive(), "length categories: short below this (mm) ...");
  r.add("mediumLengthMm", o.lengthBinsMm[1], R::positive(), "... medium below this, long from it (mm)");
  r.add("cellPadding", o.cellPadding, R::between(0, 0.16), "UV margin inside each atlas cell (a cell is 1/3 wide)");
}

}  // namespace

void registerPolystripOptions(OptionRegistry& r, PolystripOptions& strips, PatchOptions& patch,
                              PolystripAtlasOptions& atlas) {
  registerStrips(r, strips);
  registerPatch(r, patch);
  registerAtlas(r, atlas);
}

}  // namespace hairdig
