// `hairdig densify --in guides --out dense --strands N [--head H] [--points P] [--neighbours K]`:
// child strands interpolated from a guide-level groom (algorithms/common/GuideInterpolation.h),
// e.g. to score a capture of artist-made guide hair against hair of the density it stands for.
// With --head the children root on its scalp (given by --scalp, else derived from the guide roots
// and written beside the output), else between the guide roots.
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/HeadArgs.h"
#include "algorithms/pipeline/ImportArgs.h"
#include "algorithms/pipeline/StrandExport.h"

#include "algorithms/common/GuideInterpolation.h"
#include "io/StrandIO.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <memory>

namespace hairdig {

void addDensifyCommand(std::vector<CommandDef>& table) {
  table.push_back({"densify", "child strands interpolated from guide strands (k nearest guides, inverse-square root-distance blend)",
                   [](CLI::App& sub) -> CommandRunner {
                     struct Args {
                       std::string in, out;
                       GuideInterpolationOptions options;
                       ImportArgs import;
                       ExportArgs exportArgs;
                       HeadArgs head;
                     };
                     auto a = std::make_shared<Args>();
                     sub.add_option("--in", a->in, "guide strands (.hair .data .obj .abc .ply)")->required()->check(CLI::ExistingFile);
                     sub.add_option("--out", a->out, "output strands, guides first (.hair .data .obj .usda .abc)")->required();
                     sub.add_option("--strands", a->options.strands, "output strands, guides included (never fewer than the guides)")
                         ->check(CLI::Range(std::size_t(2), std::size_t(2000000)))->capture_default_str();
                     sub.add_option("--points", a->options.points, "points per output strand (0 = the most a guide has)")
                         ->check(CLI::Validator(
                             [](const std::string& v) {
                               const long n = std::strtol(v.c_str(), nullptr, 10);
                               return n == 0 || (n >= 2 && n <= 65535) ? std::string() : "expected 0 or 2-65535";
                             },
                             "0 or 2-65535"))
                         ->capture_default_str();
                     sub.add_option("--neighbours", a->options.neighbours, "guides blended per child")->check(CLI::Range(1, 16))->capture_default_str();
                     sub.add_option("--root-reach", a->options.rootReachMm,
                                    "children root within this of a guide root (mm; 0 = 2 x the median guide spacing)")
                         ->check(CLI::NonNegativeNumber)->capture_default_str();
                     sub.add_option("--seed", a->options.seed, "random seed")->capture_default_str();
                     addImportOptions(sub, a->import);
                     addExportOptions(sub, a->exportArgs);
                     addHeadOptions(sub, a->head);
                     return [a](CommandContext& ctx) {
                       if (!isStrandFormat(a->out)) throw InputError(a->out + ": unknown output strand format");
                       RunReport::Stage stage(ctx.report, "densify");
                       ctx.progress.report(0, "reading " + a->in);
                       const Hairstyle guides = loadStrandsChecked(a->in, resolveImport(a->import));
                       std::shared_ptr<const HeadModel> head;
                       if (a->head.given()) head = resolveHead(a->head, {&guides, nullptr, scalpPathBeside(a->out)});
                       ctx.progress.report(0.2, "interpolating " + std::to_string(a->options.strands) + " strands");
                       const GuideInterpolationResult r = interpolateGuides(guides, head.get(), a->options);
                       stage.set("guides", r.guides)
                           .set("strands", r.strands.strandCount())
                           .set("median_guide_spacing_mm", r.medianGuideSpacingMm)
                           .set("roots", r.rootsOnScalp ? "scalp" : "between guides");
                       writeStrandsOut(a->out, r.strands, a->exportArgs, head.get());
                       ctx.progress.report(1, "wrote " + a->out);
                     };
                   }});
}

}  // namespace hairdig
