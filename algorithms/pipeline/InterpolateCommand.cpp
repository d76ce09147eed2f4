// `hairdig interpolate A B --t 0.5 --out C [--space space.bin | --styles DIR] [--save-space F]
// [--method volume|strands]`: hairstyle interpolation (thesis 7.7, Fig. 7.10). The volume method
// encodes both styles in a PCA space of occupancy + flow volumes (algorithms/volume/
// HairstyleSpace.h), blends the codes, decodes the volume and regrows strands from the scalp; the
// strands method is the direct strand-level baseline. Without --space the space is built from A,
// B, the strand files of --styles and the synthetic presets (--synthetic-seeds seeds each).
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/ImportArgs.h"
#include "algorithms/pipeline/StrandExport.h"

#include "algorithms/scene/DefaultHead.h"
#include "algorithms/synth/HairstyleSynthesizer.h"
#include "algorithms/volume/HairstyleSpace.h"
#include "algorithms/volume/Regrow.h"
#include "io/StrandIO.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <memory>

namespace hairdig {

namespace {

double insideHeadFraction(const Hairstyle& h) {
  std::size_t n = 0;
  for (const Vec3f& p : h.points()) n += defaultHeadSdf(p) < -0.5f;
  return h.pointCount() ? double(n) / double(h.pointCount()) : 0.0;
}

}  // namespace

void addInterpolateCommand(std::vector<CommandDef>& table) {
  table.push_back({"interpolate", "7.7: interpolate two hairstyles in a PCA space of volumes (or directly on strands)",
                   [](CLI::App& sub) -> CommandRunner {
                     struct Args {
                       std::string a, b, out, space, styles, saveSpace, method = "volume";
                       float t = 0.5f;
                       std::size_t strands = 0, syntheticStrands = 1500;
                       int syntheticSeeds = 2, components = -1;
                       std::string res = "32,48,32";
                       ImportArgs import;
                       ExportArgs exportArgs;
                     };
                     auto a = std::make_shared<Args>();
                     sub.add_option("A", a->a, "hairstyle A (t = 0)")->required()->check(CLI::ExistingFile);
                     sub.add_option("B", a->b, "hairstyle B (t = 1)")->required()->check(CLI::ExistingFile);
                     sub.add_option("--t", a->t, "blend weight of B")->capture_default_str()->check(CLI::Range(0.0, 1.0));
                     sub.add_option("--out", a->out, "interpolated strands")->required();
                     sub.add_option("--space", a->space, "a saved hairstyle space (.bin)")->check(CLI::ExistingFile);
                     sub.add_option("--styles", a->styles, "folder of strand files added to the space")
                         ->check(CLI::ExistingDirectory);
                     sub.add_option("--save-space", a->saveSpace, "write the space built here");
                     sub.add_option("--method", a->method, "volume (latent space) or strands (direct)")
                         ->capture_default_str()
                         ->check(CLI::IsMember({"volume", "strands"}));
                     sub.add_option("--strands", a->strands, "strands to regrow (0 = as many as A)");
                     sub.add_option("--components", a->components, "principal components used (-1 = all)")
                         ->capture_default_str();
                     sub.add_option("--synthetic-seeds", a->syntheticSeeds,
                                    "seeds per synthetic preset in a space built here (0 = none)")
                         ->capture_default_str()
                         ->check(CLI::Range(0, 20));
                     addImportOptions(sub, a->import);
                     addExportOptions(sub, a->exportArgs);
                     return [a](CommandContext& ctx) {
                       if (!isStrandFormat(a->out)) throw InputError(a->out + ": unknown strand format for --out");
                       const ImportOptions io = resolveImport(a->import);
                       Hairstyle A, B;
                       {
                         RunReport::Stage s(ctx.report, "load");
                         A = loadStrandsChecked(a->a, io);
                         B = loadStrandsChecked(a->b, io);
                         s.set("strands_a", A.strandCount()).set("strands_b", B.strandCount());
                       }
                       Hairstyle direct;
                       {
                         RunReport::Stage s(ctx.report, "direct strand interpolation");
                         direct = interpolateStrandsDirect(A, B, a->t);
                         s.set("inside_head_fraction", insideHeadFraction(direct));
                       }
                       if (a->method == "strands") {
                         RunReport::Stage s(ctx.report, "write");
                         writeStrandsOut(a->out, direct, a->exportArgs);
                         return;
                       }
                       HairstyleSpace space;
                       HairstyleSpaceOptions so;
                       if (!a->space.empty()) {
                         RunReport::Stage s(ctx.report, "load space");
                         space = readHairstyleSpace(a->space);
                         so.resolution = space.resolution;
                         so.flowWeight = space.flowWeight;
                         s.set("styles", space.codes.cols()).set("components", space.dimension());
                       } else {
                         RunReport::Stage s(ctx.report, "build space");
                         std::vector<HairVolume> vols;
                         std::vector<std::string> names;
                         NullProgress quiet;
                         auto add = [&](const Hairstyle& h, const std::string& name) {
                           vols.push_back(spaceVolume(h, so, quiet));
                           names.push_back(name);
                         };
                         add(A, a->a);
                         add(B, a->b);
                         if (!a->styles.empty()) {
                           std::vector<std::filesystem::path> files;
                           for (const auto& e : std::filesystem::directory_iterator(a->styles))
                             if (e.is_regular_file() && isStrandFormat(e.path().string())) files.push_back(e.path());
                           std::sort(files.begin(), files.end());
                           for (const auto& f : files) add(loadStrandsChecked(f.string(), io), f.string());
                         }
                         for (int seed = 1; seed <= a->syntheticSeeds; ++seed)
                           for (const std::string& p : hairstylePresetNames()) {
                             ctx.progress.checkCancelled();
                             ctx.progress.report(0.1, "building the hairstyle space: " + p);
                             HairstyleSynthOptions ho;
                             ho.preset = p;
                             ho.seed = std::uint64_t(seed);
                             ho.strands = a->syntheticStrands;
                             add(synthesizeHairstyle(defaultHead(), ho, quiet), "synthetic:" + p + ":" + std::to_string(seed));
                           }
                         space = buildHairstyleSpace(vols, names, so, ctx.progress);
                         s.set("styles", vols.size()).set("components", space.dimension());
                         if (!a->saveSpace.empty()) writeHairstyleSpace(a->saveSpace, space);
                       }
                       Hairstyle grown;
                       {
                         RunReport::Stage s(ctx.report, "interpolate codes and regrow");
                         const Eigen::VectorXf ca = encodeVolume(space, spaceVolume(A, so, ctx.progress), a->components);
                         const Eigen::VectorXf cb = encodeVolume(space, spaceVolume(B, so, ctx.progress), a->components);
                         const HairVolume vol = decodeVolume(space, (1.f - a->t) * ca + a->t * cb);
                         RegrowOptions ro;
                         ro.strands = a->strands ? a->strands : A.strandCount();
                         ro.headSdf = [](const Vec3f& p) { return defaultHeadSdf(p); };
                         grown = regrowStrands(vol, defaultHead(), ro, ctx.progress);
                         s.set("strands", grown.strandCount()).set("inside_head_fraction", insideHeadFraction(grown));
                       }
                       if (grown.empty()) throw InputError("interpolate: no strand could be regrown from the interpolated volume");
                       RunReport::Stage s(ctx.report, "write");
                       writeStrandsOut(a->out, grown, a->exportArgs);
                     };
                   }});
}

}  // namespace hairdig
