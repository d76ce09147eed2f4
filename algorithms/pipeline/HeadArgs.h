// The head options several commands share: --head MESH replaces the built-in default head, in
// any frame (--head-units, --head-up, --forward: the file's units, up axis and the axis the face
// looks along, or --forward auto to find it from the mesh; HeadIO converts to mm, y up, face +z),
// with --scalp MASK or, without one, a scalp derived from the evidence the command has (strand
// roots, a scan's hair points, else a hairline from height; DerivedScalp) and written out for the
// TD to edit. addHeadOptions declares them, resolveHead loads the head after parsing.
// The head's units and up axis are options of their own because a head file and the strand file
// beside it often differ (USC-style .data strands are metres, their OBJ heads millimetres).
#pragma once

#include "algorithms/capture/HeadFitter.h"
#include "algorithms/pipeline/RunReport.h"
#include "model/Hairstyle.h"
#include "model/HeadModel.h"
#include "model/PointCloud.h"

#include <memory>
#include <string>

namespace CLI {
class App;
}

namespace hairdig {

struct HeadArgs {
  std::string mesh;    // empty = the default head
  std::string scalp;   // vertex list (.txt/.json) or texture (.png); empty = derived
  std::string units = "mm";
  std::string up = "y";
  std::string forward = "+z";
  bool given() const { return !mesh.empty(); }
};
void addHeadOptions(CLI::App& sub, HeadArgs& args);

// What a command knows that a derived scalp can use, and where to write it.
struct HeadEvidence {
  const Hairstyle* strands = nullptr;   // roots on this head (world mm)
  const PointCloud* cloud = nullptr;    // a scan of hair on this head (world mm)
  std::string scalpOut;                 // where a derived mask goes ("" = not written)
};
// The user head when --head is given (its scalp from --scalp, else derived from `evidence`: roots
// first, then the scan, else the hairline; logged, and written to evidence.scalpOut), else the
// built-in default head. Throws InputError for bad options or files.
std::shared_ptr<const HeadModel> resolveHead(const HeadArgs& args, const HeadEvidence& evidence = {});
// "<dir>/<stem of out>.scalp.txt": where a derived scalp mask is written beside an output.
std::string scalpPathBeside(const std::string& out);

// Writes a head fit's quality into the report stage (keys inlier_share, face_neck_points, inliers,
// rms_mm, scale, scale_min, scale_max, hair_inside_share, quality "ok" | "doubtful"), logs it, and
// when a threshold is missed warns naming --head (or --no-head-fit when the head was fitted,
// --head-units/--forward when it was given); with strict, throws InputError (exit 2) instead.
// cloudPath names the scan; fitted: the head was fitted (else a --head taken as placed).
void reportHeadFitQuality(const HeadFitQuality& quality, RunReport::Stage& stage, const std::string& cloudPath,
                          bool fitted, bool strict);

}  // namespace hairdig
