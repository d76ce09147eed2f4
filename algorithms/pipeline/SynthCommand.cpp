// `hairdig synth hairstyle|scan|photo|braid`: the embedded ground truth and its virtual
// captures (algorithms/synth/). Every output is deterministic for a seed.
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/HeadArgs.h"
#include "algorithms/pipeline/ImportArgs.h"
#include "algorithms/pipeline/StrandExport.h"

#include "algorithms/braid/BraidCurves.h"
#include "algorithms/braid/BraidScaleLines.h"
#include "algorithms/synth/BraidSynthesizer.h"
#include "algorithms/synth/Figure8BraidSynthesizer.h"
#include "algorithms/scene/CaptureRig.h"
#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/scene/PhotoRenderer.h"
#include "algorithms/synth/PhotoStyle.h"
#include "algorithms/synth/SynthStyleKeys.h"
#include "algorithms/synth/VirtualScanner.h"
#include "io/DataFile.h"
#include "io/ImageIO.h"
#include "io/MeshIO.h"
#include "io/OrientationMapIO.h"
#include "io/PointCloudPly.h"
#include "io/StrandIO.h"
#include "io/json/CameraJson.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

namespace hairdig {
namespace {

struct HairstyleArgs {
  HairstyleSynthOptions options;
  std::vector<std::string> styles;   // --style KEY=VALUE (SynthStyleKeys)
  std::string out;
  HeadArgs head;
  ExportArgs exportArgs;
};

// --style KEY=VALUE: a style parameter by its recipe key; a wrong key or value is an InputError.
void applyStyleArgs(const std::vector<std::string>& args, HairstyleSynthOptions& o) {
  for (const std::string& arg : args) {
    const auto eq = arg.find('=');
    const SynthStyleKey* k = eq == std::string::npos ? nullptr : findSynthStyleKey(arg.substr(0, eq));
    if (!k) {
      std::string valid;
      for (const auto& key : synthStyleKeys()) valid += (valid.empty() ? "" : ", ") + std::string(key.key);
      throw InputError("--style " + arg + ": expected KEY=VALUE with KEY one of " + valid);
    }
    const std::string value = arg.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v) || v < k->lo || v > k->hi)
      throw InputError("--style " + arg + ": expected a number in [" + std::to_string(k->lo) + ", " +
                       std::to_string(k->hi) + "]");
    setSynthStyleValue(o, *k, float(v));
  }
}

struct ScanArgs {
  std::string hairstyle, out, visibleOut, camerasOut;
  VirtualScanOptions options;
  bool noBody = false, ascii = false;
  HeadArgs head;
  ImportArgs import;
};

struct PhotoArgs {
  std::string hairstyle, out, maskOut, orientationOut, orientationPreview, cameraOut, cameraIn;
  std::string view = "front";
  int size = 1024;
  bool sizeGiven = false;
  std::optional<std::uint64_t> randomize;   // --randomize SEED: a drawn PhotoStyle
  std::string hairColor, background;        // override the drawn (or default) style
  PhotoRenderOptions options;
  HeadArgs head;
  ImportArgs import;
};

struct BraidArgs {
  BraidSynthOptions options;
  Figure8BraidOptions figure8;
  std::string model = "procedural", type = "three-strand", out;
  bool ascii = false;
  // figure8: the shared options the user gave (their shown defaults are the procedural model's).
  bool lengthGiven = false, bendGiven = false, noiseGiven = false, orientationNoiseGiven = false,
       outliersGiven = false, seedGiven = false;
};

// The figure-eight generator's options: its own defaults, overridden by the shared options given.
Figure8BraidOptions figure8Options(const BraidArgs& a) {
  Figure8BraidOptions o = a.figure8;
  if (a.lengthGiven) o.lengthMm = a.options.lengthMm;
  if (a.bendGiven) o.bend = a.options.bend;
  if (a.noiseGiven) o.noiseMm = a.options.scan.positionNoiseMm;
  if (a.orientationNoiseGiven) o.orientationNoiseDeg = a.options.scan.orientationNoiseDeg;
  if (a.outliersGiven) o.outlierFraction = a.options.scan.outlierFraction;
  if (a.seedGiven) o.seed = a.options.seed;
  return o;
}

// Reads the ground-truth strands a capture is simulated from, as a report stage.
Hairstyle loadTruth(CommandContext& ctx, const std::string& path, const ImportArgs& import) {
  RunReport::Stage s(ctx.report, "load");
  Hairstyle h = loadStrandsChecked(path, resolveImport(import));
  s.set("strands", h.strandCount());
  return h;
}

void runHairstyle(const HairstyleArgs& a, CommandContext& ctx) {
  auto head = resolveHead(a.head, {nullptr, nullptr, scalpPathBeside(a.out)});
  Hairstyle h;
  {
    RunReport::Stage s(ctx.report, "synthesize hairstyle");
    HairstyleSynthOptions options = a.options;
    applyStyleArgs(a.styles, options);
    h = synthesizeHairstyle(*head, options, ctx.progress);
    s.set("preset", a.options.preset).set("strands", h.strandCount()).set("points", h.pointCount());
  }
  RunReport::Stage s(ctx.report, "write");
  writeStrandsOut(a.out, h, a.exportArgs, head.get());
}

void runScan(const ScanArgs& a, CommandContext& ctx) {
  const Hairstyle truth = loadTruth(ctx, a.hairstyle, a.import);
  auto head = resolveHead(a.head, {&truth, nullptr, scalpPathBeside(a.out)});
  VirtualScanOptions opt = a.options;
  opt.bodyPoints = !a.noBody;
  VirtualScan scan;
  {
    RunReport::Stage s(ctx.report, "virtual scan");
    scan = synthesizeScan(truth, *head, opt, ctx.progress);
    s.set("points", scan.cloud.size()).set("visible_truth_points", scan.visibleTruth.size())
        .set("cameras", scan.cameras.size());
  }
  RunReport::Stage s(ctx.report, "write");
  writePointCloudPly(a.out, scan.cloud, a.ascii ? PlyEncoding::Ascii : PlyEncoding::BinaryLittleEndian);
  if (!a.visibleOut.empty()) writePointCloudPly(a.visibleOut, scan.visibleTruth, PlyEncoding::BinaryLittleEndian);
  if (!a.camerasOut.empty()) writeCamerasJson(a.camerasOut, scan.cameras);
}

// The photo's options: the default studio, or with --randomize a drawn PhotoStyle (its size
// unless --size or --camera is given); --hair-color and --background override either.
void photoOptions(const PhotoArgs& a, PhotoRenderOptions& opt, PhotoDegradeOptions& degrade, nlohmann::json& styleJson) {
  if (!a.cameraIn.empty()) {
    auto cams = readCamerasJson(a.cameraIn);
    if (cams.size() != 1) throw InputError(a.cameraIn + ": expected exactly one camera, found " + std::to_string(cams.size()));
    opt.camera = cams.front();
  } else {
    opt.camera = viewCamera(a.view, a.size, a.size);
  }
  if (a.randomize) {
    PhotoStyle style = randomPhotoStyle(*a.randomize);
    if (!a.hairColor.empty()) style.hair = parseHairColorPreset(a.hairColor, "--hair-color");
    if (!a.background.empty()) style.background = parseBackdropKind(a.background, "--background");
    if (a.sizeGiven || !a.cameraIn.empty()) style.size = opt.camera.width;
    applyPhotoStyle(style, opt, degrade, a.sizeGiven || !a.cameraIn.empty() ? "" : a.view);
    styleJson = photoStyleJson(style);
    return;
  }
  if (!a.hairColor.empty()) {
    const HairColorPreset p = parseHairColorPreset(a.hairColor, "--hair-color");
    opt.hairColor = hairColorAlbedo(p);
    opt.whiteStrandFraction = hairWhiteFraction(p);
  }
  if (!a.background.empty()) opt.backdrop.kind = parseBackdropKind(a.background, "--background");
}

void runPhoto(const PhotoArgs& a, CommandContext& ctx) {
  // Names first: a typo fails before the strands are read.
  if (!a.hairColor.empty()) parseHairColorPreset(a.hairColor, "--hair-color");
  if (!a.background.empty()) parseBackdropKind(a.background, "--background");
  const Hairstyle truth = loadTruth(ctx, a.hairstyle, a.import);
  auto head = resolveHead(a.head, {&truth, nullptr, scalpPathBeside(a.out)});
  PhotoRenderOptions opt = a.options;
  PhotoDegradeOptions degrade;
  nlohmann::json styleJson;
  photoOptions(a, opt, degrade, styleJson);
  RenderedPhoto photo;
  {
    RunReport::Stage s(ctx.report, "render photo");
    photo = renderPhoto(truth, *head, opt, ctx.progress);
    s.set("width", photo.image.width).set("height", photo.image.height);
    if (!styleJson.is_null()) s.set("style", styleJson);
  }
  if (degrade.any()) {
    RunReport::Stage s(ctx.report, "degrade photo");
    photo.image = degradePhoto(photo.image, degrade);
  }
  RunReport::Stage s(ctx.report, "write");
  writePhoto(a.out, photo.image);
  if (!a.maskOut.empty()) writePhoto(a.maskOut, photo.hairMask);
  if (!a.orientationOut.empty()) writeOrientationMap(a.orientationOut, photo.orientation);
  if (!a.orientationPreview.empty()) writePhoto(a.orientationPreview, orientationMapToColor(photo.orientation));
  if (!a.cameraOut.empty()) writeCamerasJson(a.cameraOut, {photo.camera});
}

void runBraid(const BraidArgs& a, CommandContext& ctx) {
  const HeadModel& head = defaultHead();
  BraidSynthOptions opt = a.options;
  if (a.model != "procedural" && a.model != "figure8")
    throw InputError("synth braid: unknown --model '" + a.model + "' (procedural or figure8)");
  if (a.model == "figure8" && a.type != "three-strand")
    throw InputError("synth braid: --model figure8 makes three-strand braids only (got --type " + a.type + ")");
  if (!parseBraidType(a.type, opt.type) || opt.type == BraidType::Custom)
    throw InputError("synth braid: unknown --type '" + a.type +
                     "' (three-strand, four-strand, dutch-five-strand or fishtail)");
  BraidSynthResult r;
  {
    RunReport::Stage s(ctx.report, "synthesize braid");
    r = a.model == "figure8" ? synthesizeFigure8Braid(head, figure8Options(a), ctx.progress)
                             : synthesizeBraid(head, opt, ctx.progress);
    s.set("type", a.type).set("braids", r.truth.braids.size()).set("centerlines", r.truth.centerlineCount())
        .set("strands", r.hair.strandCount()).set("scan_points", r.scan.cloud.size())
        .set("hair_points", r.hairCloud.size());
  }
  RunReport::Stage s(ctx.report, "write");
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(a.out, ec);
  if (ec) throw InputError(a.out + ": cannot create the output folder (" + ec.message() + ")");
  const fs::path d(a.out);
  const PlyEncoding enc = a.ascii ? PlyEncoding::Ascii : PlyEncoding::BinaryLittleEndian;
  writePointCloudPly((d / "scan.ply").string(), r.hairCloud, enc);
  writePointCloudPly((d / "scan-full.ply").string(), r.scan.cloud, enc);
  writeScaleLinesJson((d / "lines.json").string(), r.scaleLines);
  writeBraidCurvesJson((d / "truth-centerlines.json").string(), r.truth);
  const TriangleMesh tubes = braidTubeMesh(r.truth);
  writeMesh((d / "truth-tubes.obj").string(), tubes);
  writeMesh((d / "truth-tubes.ply").string(), tubes);
  saveHairstyle((d / "truth-strands.data").string(), r.hair);
}

// One subcommand each: its options, and the runner it chooses when given.
void addHairstyleSubcommand(CLI::App& sub, const std::shared_ptr<CommandRunner>& chosen) {
  auto h = std::make_shared<HairstyleArgs>();
  CLI::App* hs = sub.add_subcommand("hairstyle", "a synthetic hairstyle rooted on the head's scalp");
  std::string presets;
  for (const auto& p : hairstylePresetNames()) presets += (presets.empty() ? "" : ", ") + p;
  hs->add_option("--preset", h->options.preset, "one of: " + presets)->capture_default_str();
  hs->add_option("--strands", h->options.strands, "number of strands")
      ->check(CLI::Range(1, 2000000))->capture_default_str();
  hs->add_option("--samples", h->options.samplesPerStrand, "points per strand")
      ->check(CLI::Range(2, 65535))->capture_default_str();
  hs->add_option("--seed", h->options.seed, "random seed")->capture_default_str();
  hs->add_option_function<float>("--length", [h](float v) { h->options.length = v; },
                                 "strand length (mm; default per preset)")
      ->check(CLI::Range(1.0, 3000.0));
  hs->add_option_function<float>("--volume", [h](float v) { h->options.volume = v; },
                                 "lift of the hair layer above the scalp (mm; default per preset)")
      ->check(CLI::Range(0.0, 60.0));
  hs->add_option_function<float>("--fringe-sweep", [h](float v) { h->options.fringeSweep = v; },
                                 "a side-swept fringe: sideways per forward (+x or -x; default none, bob-bangs straight)")
      ->check(CLI::Range(-4.0, 4.0));
  std::string styleKeys;
  for (const auto& k : synthStyleKeys()) styleKeys += (styleKeys.empty() ? "" : ", ") + std::string(k.key);
  hs->add_option_function<std::vector<std::string>>(
        "--style", [h](const std::vector<std::string>& v) { h->styles = v; },
        "KEY=VALUE, repeatable: any style parameter of a database recipe (mm where the key says so): " +
            styleKeys)
      ->take_all();
  hs->add_option("--out", h->out, "output strands (.hair .data .obj .usda .abc)")->required();
  addExportOptions(*hs, h->exportArgs);
  addHeadOptions(*hs, h->head);
  hs->callback([chosen, h] { *chosen = [h](CommandContext& c) { runHairstyle(*h, c); }; });
}

void addScanSubcommand(CLI::App& sub, const std::shared_ptr<CommandRunner>& chosen) {
  auto s = std::make_shared<ScanArgs>();
  CLI::App* sc = sub.add_subcommand("scan", "a multi-view-stereo-like point cloud of a hairstyle");
  sc->add_option("--hairstyle", s->hairstyle, "ground-truth strands")->required()->check(CLI::ExistingFile);
  sc->add_option("--out", s->out, "output point cloud (.ply)")->required();
  sc->add_option("--visible-out", s->visibleOut, "the truth points the cameras saw (.ply: x y z ox oy oz)");
  sc->add_option("--cameras-out", s->camerasOut, "the virtual cameras (.json)");
  sc->add_option("--cameras", s->options.cameras, "number of virtual cameras")
      ->check(CLI::Range(2, 200))->capture_default_str();
  sc->add_option("--noise", s->options.positionNoiseMm, "position noise sigma (mm)")
      ->check(CLI::Range(0.0, 50.0))->capture_default_str();
  sc->add_option("--orientation-noise", s->options.orientationNoiseDeg, "orientation noise sigma (degrees)")
      ->check(CLI::Range(0.0, 90.0))->capture_default_str();
  sc->add_option("--outliers", s->options.outlierFraction, "fraction of the cloud that is outliers")
      ->check(CLI::Range(0.0, 0.95))->capture_default_str();
  sc->add_option("--holes", s->options.holeFraction, "fraction of the surface dropped in blobs")
      ->check(CLI::Range(0.0, 0.9))->capture_default_str();
  sc->add_option("--spacing", s->options.pointSpacingMm, "approximate point spacing (mm)")
      ->check(CLI::Range(0.2, 20.0))->capture_default_str();
  sc->add_flag("--no-body", s->noBody, "no points on face, neck and shoulders");
  sc->add_flag("--ascii", s->ascii, "write ASCII PLY");
  sc->add_option("--seed", s->options.seed, "random seed")->capture_default_str();
  addHeadOptions(*sc, s->head);
  addImportOptions(*sc, s->import);
  sc->callback([chosen, s] { *chosen = [s](CommandContext& c) { runScan(*s, c); }; });
}

void addPhotoSubcommand(CLI::App& sub, const std::shared_ptr<CommandRunner>& chosen) {
  auto p = std::make_shared<PhotoArgs>();
  CLI::App* ph = sub.add_subcommand("photo", "a rendered reference photo with camera, hair mask and true orientation map");
  ph->add_option("--hairstyle", p->hairstyle, "strands to render")->required()->check(CLI::ExistingFile);
  ph->add_option("--out", p->out, "output image (.png)")->required();
  ph->add_option("--view", p->view, "front, side, back, left, right or three-quarter")->capture_default_str();
  ph->add_option_function<int>("--size", [p](int v) { p->size = v, p->sizeGiven = true; },
                               "image width and height (pixels; default 1024, with --randomize drawn in 400..1200)")
      ->check(CLI::Range(64, 8192));
  ph->add_option("--camera", p->cameraIn, "camera (.json) instead of --view/--size")->check(CLI::ExistingFile);
  ph->add_option("--camera-out", p->cameraOut, "write the camera (.json)");
  ph->add_option("--mask-out", p->maskOut, "write the hair mask (.png, 255 = hair)");
  ph->add_option("--orientation-out", p->orientationOut,
                 "write the true 2-D orientation map (16-bit .png: red = angle/pi, green = confidence)");
  ph->add_option("--orientation-preview", p->orientationPreview,
                 "write the orientation map for viewing (.png, hue = 2*angle)");
  ph->add_option("--seed", p->options.seed, "random seed")->capture_default_str();
  ph->add_option_function<std::uint64_t>("--randomize", [p](std::uint64_t v) { p->randomize = v; },
                                         "domain randomisation: draw hair colour, skin, lights, background, "
                                         "size, blur, noise and JPEG quality from this seed (--report lists them)");
  ph->add_option("--hair-color", p->hairColor, "black, brown, blonde, red or grey (default brown, or drawn)");
  ph->add_option("--background", p->background, "studio, gradient or clutter (default studio, or drawn)");
  addHeadOptions(*ph, p->head);
  addImportOptions(*ph, p->import);
  ph->callback([chosen, p] { *chosen = [p](CommandContext& c) { runPhoto(*p, c); }; });
}

void addBraidSubcommand(CLI::App& sub, const std::shared_ptr<CommandRunner>& chosen) {
  auto b = std::make_shared<BraidArgs>();
  CLI::App* br = sub.add_subcommand(
      "braid", "a braided hairstyle on the default head, its depth scan and ground truth (chapter 4)");
  br->add_option("--type", b->type, "three-strand, four-strand, dutch-five-strand or fishtail")
      ->capture_default_str();
  br->add_option("--length", b->options.lengthMm, "braid length (mm)")->check(CLI::Range(10.0, 2000.0))
      ->capture_default_str();
  br->add_option("--bend", b->options.bend, "total sideways bend over the braid (rad)")
      ->check(CLI::Range(-3.0, 3.0))->capture_default_str();
  br->add_option("--twist", b->options.twist, "total twist about the braid axis (rad)")
      ->check(CLI::Range(-12.0, 12.0))->capture_default_str();
  br->add_option("--width-taper", b->options.widthTaper,
                 "width and thickness shrink to (1 - X) at the braid's end")
      ->check(CLI::Range(0.0, 0.9))->capture_default_str();
  br->add_option("--braids", b->options.braids, "1 (centre back) or 2 (left and right)")
      ->check(CLI::Range(1, 2))->capture_default_str();
  br->add_option("--size", b->options.sizeScale, "scale of the braid model")
      ->check(CLI::Range(0.2, 5.0))->capture_default_str();
  br->add_option("--strands", b->options.hairStrands, "hair strands")
      ->check(CLI::Range(10, 200000))->capture_default_str();
  br->add_option("--noise", b->options.scan.positionNoiseMm, "scan position noise sigma (mm)")
      ->check(CLI::Range(0.0, 20.0))->capture_default_str();
  br->add_option("--orientation-noise", b->options.scan.orientationNoiseDeg,
                 "scan orientation noise sigma (degrees)")
      ->check(CLI::Range(0.0, 90.0))->capture_default_str();
  br->add_option("--outliers", b->options.scan.outlierFraction, "fraction of outliers in the scan")
      ->check(CLI::Range(0.0, 0.9))->capture_default_str();
  br->add_option("--seed", b->options.seed, "random seed")->capture_default_str();
  br->add_option("--model", b->model,
                 "procedural (the patch models of chapter 4) or figure8: a second generator, "
                 "three strands on the classic figure-eight about an axis bending backwards, "
                 "fibres in tubes, a one-sided depth scan from behind with outliers "
                 "(scan.ply keeps them); it takes --length, --bend, --noise, "
                 "--orientation-noise, --outliers and --seed when given (its defaults: 180 mm, "
                 "0.6 rad, 0.4 mm, 8 deg, 0.03) and the options below")
      ->check(CLI::IsMember({"procedural", "figure8"}))->capture_default_str();
  br->add_option("--period", b->figure8.periodMm, "figure8: pattern period at the braid's top (mm)")
      ->check(CLI::Range(10.0, 300.0))->capture_default_str();
  br->add_option("--period-end", b->figure8.periodEndMm,
                 "figure8: pattern period at the braid's end (mm), linear in between")
      ->check(CLI::Range(10.0, 300.0))->capture_default_str();
  br->add_option("--tube-radius", b->figure8.tubeRadiusMm, "figure8: radius of the fibre tubes (mm)")
      ->check(CLI::Range(0.3, 50.0))->capture_default_str();
  br->add_option("--fibre-aspect", b->figure8.fibreAspect,
                 "figure8: depth / width of a strand's cross-section (1 = round)")
      ->check(CLI::Range(0.1, 1.0))->capture_default_str();
  br->add_option("--loose-fibres", b->figure8.looseFibres, "figure8: loose fibres lying over the braid")
      ->check(CLI::Range(0, 20000))->capture_default_str();
  br->add_option("--occlusion", b->figure8.occlusionMm,
                 "figure8: length of braid hidden from the scanner past 55 % of it (mm)")
      ->check(CLI::Range(0.0, 1000.0))->capture_default_str();
  br->add_option("--out", b->out,
                 "output folder: scan.ply (hair points), scan-full.ply (with labels), lines.json, "
                 "truth-centerlines.json, truth-tubes.obj/.ply, truth-strands.data")
      ->required();
  br->add_flag("--ascii", b->ascii, "write ASCII PLY");
  br->callback([chosen, b, br] {
    b->lengthGiven = br->count("--length") > 0;
    b->bendGiven = br->count("--bend") > 0;
    b->noiseGiven = br->count("--noise") > 0;
    b->orientationNoiseGiven = br->count("--orientation-noise") > 0;
    b->outliersGiven = br->count("--outliers") > 0;
    b->seedGiven = br->count("--seed") > 0;
    *chosen = [b](CommandContext& c) { runBraid(*b, c); };
  });
}

}  // namespace

void addSynthCommand(std::vector<CommandDef>& table) {
  table.push_back({"synth", "generate ground truth and virtual captures: hairstyle | scan | photo | braid",
                   [](CLI::App& sub) -> CommandRunner {
                     sub.require_subcommand(1);
                     auto chosen = std::make_shared<CommandRunner>();
                     addHairstyleSubcommand(sub, chosen);
                     addScanSubcommand(sub, chosen);
                     addPhotoSubcommand(sub, chosen);
                     addBraidSubcommand(sub, chosen);
                     return [chosen](CommandContext& ctx) {
                       if (*chosen) (*chosen)(ctx);
                     };
                   }});
}

}  // namespace hairdig
