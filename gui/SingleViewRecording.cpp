#include "gui/SingleViewRecording.h"

#include "algorithms/common/OptionRegistry.h"
#include "algorithms/pipeline/PipelineStepBuilder.h"
#include "algorithms/singleview/HairstyleDatabase.h"
#include "algorithms/singleview/SingleViewOptionRegistry.h"
#include "io/ImageIO.h"
#include "io/json/CameraJson.h"
#include "io/json/StrokesJson.h"

#include <filesystem>
#include <stdexcept>

namespace hairdig {

bool photoFileOnDisk(const CameraPhoto& p) {
  std::error_code ec;
  return !p.photo().path.empty() && std::filesystem::is_regular_file(p.photo().path, ec);
}

PipelineStep singleViewStep(const std::string& photo, bool mask, const std::string& database, const SingleViewOptions& o) {
  PipelineStepBuilder b("single-view");
  b.set("photo", photo).set("strokes", "strokes.json").set("camera", "camera.json");
  if (mask) b.set("mask", "mask.png");
  if (!database.empty()) b.set("db", database);
  b.set("strands", o.strands).set("seed", o.seed).set("out", "single-view");
  // Every other option that differs from the command's default, through the option registry.
  SingleViewOptions bound;
  OptionRegistry registry;
  registerSingleViewOptions(registry, bound);
  bound = o;
  for (const std::string& item : registry.changedItems()) b.set("tune", item);
  return b.step();
}

std::vector<std::string> writeSingleViewInputs(const std::string& dir, const CameraPhoto& photo, std::vector<Stroke2D> guides,
                                               const Camera& camera, const CameraPhoto* mask, const HairstyleDatabase* database) {
  const std::filesystem::path d(dir);
  for (Stroke2D& s : guides) s.photoIndex = 0;   // the script's single photo
  if (guides.empty()) throw std::runtime_error("the pipeline's single-view step needs guide strokes; the photo has none now");
  std::vector<std::string> written{"strokes.json", "camera.json"};
  writeStrokesJson((d / "strokes.json").string(), guides, photo.photo().width, photo.photo().height);
  writeCameraJson((d / "camera.json").string(), camera);
  if (mask) {
    writePhoto((d / "mask.png").string(), mask->photo());
    written.push_back("mask.png");
  }
  if (!photoFileOnDisk(photo)) {
    writePhoto((d / "photo.png").string(), photo.photo());
    written.push_back("photo.png");
  }
  if (database) {
    writeHairstyleDatabase((d / "database.hdb").string(), *database);
    written.push_back("database.hdb");
  }
  return written;
}

}  // namespace hairdig
