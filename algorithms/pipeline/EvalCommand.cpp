// `hairdig eval --pred A --truth B [--visible V] [--head H --scalp S]`: point-wise precision,
// recall and F1 at (2 mm, 20°), (3 mm, 30°), (4 mm, 40°) and the strand-level measures of
// algorithms/common/StrandMetrics.h, as one JSON object on stdout.
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/HeadArgs.h"
#include "algorithms/pipeline/ImportArgs.h"

#include "algorithms/common/StrandMetrics.h"
#include "io/PointCloudPly.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

namespace hairdig {

void addEvalCommand(std::vector<CommandDef>& table) {
  table.push_back({"eval", "precision/recall/F1 of predicted strands against ground truth (JSON on stdout)",
                   [](CLI::App& sub) -> CommandRunner {
                     struct Args {
                       std::string pred, truth, visible;
                       HeadArgs head;
                       ImportArgs import;
                     };
                     auto a = std::make_shared<Args>();
                     sub.add_option("--pred", a->pred, "predicted strands")->required()->check(CLI::ExistingFile);
                     sub.add_option("--truth", a->truth, "ground-truth strands")->required()->check(CLI::ExistingFile);
                     sub.add_option("--visible", a->visible,
                                    "point cloud (.ply) of the truth points the capture could see "
                                    "(as `synth scan --visible-out` writes it)")
                         ->check(CLI::ExistingFile);
                     addHeadOptions(sub, a->head);
                     addImportOptions(sub, a->import);
                     return [a](CommandContext& ctx) {
                       const ImportOptions io = resolveImport(a->import);
                       Hairstyle pred, truth;
                       PointCloud visible;
                       std::shared_ptr<const HeadModel> head;
                       {
                         RunReport::Stage s(ctx.report, "load");
                         pred = loadStrandsChecked(a->pred, io);
                         truth = loadStrandsChecked(a->truth, io);
                         if (!a->visible.empty()) {
                           visible = readPointCloudPly(a->visible);
                           if (visible.empty()) throw InputError(a->visible + ": the visible-truth cloud has no points");
                         }
                         head = resolveHead(a->head, {&truth, nullptr, {}});
                         s.set("pred_strands", pred.strandCount()).set("truth_strands", truth.strandCount());
                       }
                       EvalOptions opt;
                       if (!a->visible.empty()) opt.visible = &visible;
                       opt.head = head.get();
                       // rooted_fraction: against --head's scalp when given, else against the
                       // surface sampled by the truth roots, so a style on any head works.
                       opt.rootedAgainstHeadScalp = a->head.given();
                       EvalResult r;
                       {
                         RunReport::Stage s(ctx.report, "evaluate");
                         r = evaluateStrands(pred, truth, opt, ctx.progress);
                         s.set("pred_points", pred.pointCount()).set("truth_points", truth.pointCount());
                       }
                       const std::string text = evalResultToJson(r).dump(2);
                       std::printf("%s\n", text.c_str());
                       std::fflush(stdout);
                     };
                   }});
}

}  // namespace hairdig
