// `hairdig resample --in A --out B --points N [--units --up --points-per-strand]`: every strand to N
// points evenly spaced by arc length, root and tip kept (algorithms/common/StrandResample.h), so
// point counts match what the next tool expects (GaussianHaircut, HAAR: 100). Formats and units
// pass through as in `hairdig convert` (io/StrandIO.h).
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/ImportArgs.h"

#include "algorithms/common/StrandResample.h"
#include "io/StrandIO.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <memory>

namespace hairdig {

std::function<void(Hairstyle&)> resampleEdit(std::size_t points, RunReport::Stage& stage) {
  if (points == 0) return {};
  return [points, &stage](Hairstyle& h) {
    stage.set("strands", h.strandCount()).set("points_in", h.pointCount());
    h = resampleStrands(h, points);
    stage.set("points_out", h.pointCount());
  };
}

void addResampleOption(CLI::App& sub, std::size_t& points) {
  sub.add_option("--points", points, "resample every strand to N points evenly spaced by arc length (root and tip kept)")
      ->check(CLI::Range(std::size_t(2), std::size_t(65535)));
}

void addResampleCommand(std::vector<CommandDef>& table) {
  table.push_back({"resample", "resample strands to N points each (arc-length uniform, root and tip kept)",
                   [](CLI::App& sub) -> CommandRunner {
                     struct Args {
                       std::string in, out;
                       std::size_t points = 0;
                       ImportArgs import;
                       ExportArgs exportArgs;
                     };
                     auto a = std::make_shared<Args>();
                     sub.add_option("--in", a->in, "input strands (.hair .data .obj .abc .ply)")->required()->check(CLI::ExistingFile);
                     sub.add_option("--out", a->out, "output strands (.hair .data .obj .usda .abc)")->required();
                     addResampleOption(sub, a->points);
                     sub.get_option("--points")->required();
                     addImportOptions(sub, a->import);
                     addExportOptions(sub, a->exportArgs);
                     return [a](CommandContext& ctx) {
                       if (!isStrandFormat(a->out)) throw InputError(a->out + ": unknown output strand format");
                       RunReport::Stage stage(ctx.report, "resample");
                       ctx.progress.report(0, "resampling " + a->in);
                       convertStrands(a->in, a->out, resolveImport(a->import), resolveExport(a->exportArgs),
                                      resampleEdit(a->points, stage));
                       ctx.progress.report(1, "resampled");
                     };
                   }});
}

}  // namespace hairdig
