// SingleViewRecording: Finish strands as a step of a saved pipeline. The `hairdig single-view`
// step is built from the command's own option definitions (PipelineStepBuilder, the single-view
// option registry: only options that differ from the command's defaults become --tune items), and
// the files it reads (strokes.json, camera.json, mask.png, photo.png when the photo is not a file
// on disk, database.hdb when the database is not the built-in one or a file) are written beside
// the script, so `hairdig run` redoes Finish strands bit for bit.
#pragma once

#include "algorithms/singleview/SingleViewPipeline.h"
#include "model/Layer.h"
#include "model/Document.h"

#include <string>
#include <vector>

namespace hairdig {

struct HairstyleDatabase;

// A photo imported from a file the pipeline can read (a synthetic photo only has a name).
bool photoFileOnDisk(const CameraPhoto& p);

// photo: the path the step reads; mask: whether it reads mask.png; database: "" = the built-in one.
PipelineStep singleViewStep(const std::string& photo, bool mask, const std::string& database, const SingleViewOptions& o);

// Writes the step's inputs into dir; returns the names of the files written. database = nullptr:
// none to write. Throws std::runtime_error when there are no guide strokes.
std::vector<std::string> writeSingleViewInputs(const std::string& dir, const CameraPhoto& photo, std::vector<Stroke2D> guides,
                                               const Camera& camera, const CameraPhoto* mask, const HairstyleDatabase* database);

}  // namespace hairdig
