// `hairdig polystrips --in strands --out strips.obj [--views 8] [--atlas strips.json] [--tune KEY=VALUE ...]`: 6.3:
// strands grouped into textured polygonal strips, scalp-coverage patching from multi-view alpha
// maps, exported as .obj with atlas UVs plus a JSON of per-strip size categories.
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/HeadArgs.h"
#include "algorithms/pipeline/ImportArgs.h"
#include "algorithms/pipeline/TuneArgs.h"

#include "algorithms/polystrip/PolystripExport.h"
#include "algorithms/polystrip/PolystripOptionRegistry.h"
#include "algorithms/polystrip/PolystripPatching.h"
#include "algorithms/polystrip/Polystrips.h"
#include "io/AtomicFile.h"
#include "io/FileExtension.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>

namespace hairdig {

void addPolystripsCommand(std::vector<CommandDef>& table) {
  table.push_back({"polystrips", "6.3: strands -> textured polystrips with scalp-coverage patching (.obj + atlas .json)",
                   [](CLI::App& sub) -> CommandRunner {
                     struct Args {
                       std::string in, out, atlas;
                       bool noPatch = false;
                       PolystripOptions strips;
                       PatchOptions patch;
                       PolystripAtlasOptions atlasOptions;
                       TuneArgs tune;
                       HeadArgs head;
                       ImportArgs import;
                     };
                     auto a = std::make_shared<Args>();
                     sub.add_option("--in", a->in, "strands (.hair .data .obj .ply)")->required()->check(CLI::ExistingFile);
                     sub.add_option("--out", a->out, "polystrip mesh (.obj with UVs)")->required();
                     sub.add_option("--atlas", a->atlas, "per-strip size categories (.json); default: --out with .json");
                     sub.add_option("--views", a->patch.views, "alpha-map views for scalp coverage")
                         ->capture_default_str()
                         ->check(CLI::Range(1, 64));
                     sub.add_option("--image-size", a->patch.imageSize, "alpha-map size (pixels)")
                         ->capture_default_str()
                         ->check(CLI::Range(16, 4096));
                     sub.add_option("--max-half-width", a->strips.maxHalfWidthMm, "cap of each strip side (mm)")
                         ->capture_default_str()
                         ->check(CLI::PositiveNumber);
                     sub.add_flag("--no-patch", a->noPatch, "skip the scalp-coverage patching");
                     addHeadOptions(sub, a->head);
                     addImportOptions(sub, a->import);
                     addTuneOptions(sub, a->tune, registerPolystripOptions);
                     return [a](CommandContext& ctx) {
                       applyTunes(a->tune, registerPolystripOptions, a->strips, a->patch, a->atlasOptions);
                       if (lowercaseExtension(a->out) != ".obj") throw InputError(a->out + ": --out must be an .obj file");
                       const std::string atlas =
                           a->atlas.empty() ? std::filesystem::path(a->out).replace_extension(".json").string() : a->atlas;
                       Hairstyle hair;
                       {
                         RunReport::Stage s(ctx.report, "load");
                         hair = loadStrandsChecked(a->in, resolveImport(a->import));
                         s.set("strands", hair.strandCount());
                       }
                       const auto head = resolveHead(a->head);
                       std::vector<Polystrip> strips;
                       {
                         RunReport::Stage s(ctx.report, "polystrips");
                         SubProgress sub(ctx.progress, 0.0, 0.5, "polystrips");
                         strips = buildPolystrips(hair, a->strips, sub);
                         s.set("strips", strips.size());
                       }
                       nlohmann::ordered_json coverage;
                       {
                         RunReport::Stage s(ctx.report, "patching");
                         SubProgress sub(ctx.progress, 0.5, 1.0, "patching");
                         if (a->noPatch) {
                           const ScalpCoverage c = scalpCoverage(strips, *head, a->patch);
                           coverage = {{"views", a->patch.views}, {"before", c.coverage}, {"after", c.coverage}, {"patches", 0}};
                         } else {
                           const PatchResult r = patchPolystrips(strips, *head, a->patch, sub);
                           coverage = {{"views", a->patch.views},
                                       {"before", r.before.coverage},
                                       {"after", r.after.coverage},
                                       {"patches", r.added},
                                       {"iterations", r.iterations}};
                         }
                         s.set("coverage_before", coverage["before"]).set("coverage_after", coverage["after"]);
                         s.set("patches", coverage["patches"]);
                       }
                       RunReport::Stage s(ctx.report, "write");
                       const PolystripAtlasOptions& ao = a->atlasOptions;
                       nlohmann::ordered_json j = polystripAtlasJson(strips, ao);
                       j["scalp_coverage"] = coverage;
                       s.set("strips", strips.size()).set("triangles", j["triangles"]);
                       writePolystripObj(a->out, strips, ao);
                       writeFileAtomically(atlas, j.dump(2) + "\n");
                     };
                   }});
}

}  // namespace hairdig
