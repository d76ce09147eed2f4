// `hairdig convert IN OUT [--units --up --points N]`: any strand format to any other. Coordinates
// are copied bit for bit unless a unit or axis change is needed (see io/StrandIO.h), so
// .data -> .hair -> .data is exact; --points N resamples every strand (as `hairdig resample`).
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/ImportArgs.h"

#include "io/StrandIO.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <memory>

namespace hairdig {

void addConvertCommand(std::vector<CommandDef>& table) {
  table.push_back({"convert", "convert strands between .hair .data .obj .usda (and read peers' strand .ply)", [](CLI::App& sub) -> CommandRunner {
                     struct Args {
                       std::string in, out;
                       ImportArgs import;
                       std::size_t points = 0;
                     };
                     auto a = std::make_shared<Args>();
                     sub.add_option("IN", a->in, "input strands (.hair .data .obj .ply)")->required()->check(CLI::ExistingFile);
                     sub.add_option("OUT", a->out, "output strands (.hair .data .obj .usda)")->required();
                     addImportOptions(sub, a->import);
                     addResampleOption(sub, a->points);
                     return [a](CommandContext& ctx) {
                       if (!isStrandFormat(a->out)) throw InputError(a->out + ": unknown output strand format");
                       RunReport::Stage stage(ctx.report, "convert");
                       ctx.progress.report(0, "converting " + a->in);
                       convertStrands(a->in, a->out, resolveImport(a->import), resampleEdit(a->points, stage));
                       ctx.progress.report(1, "converted");
                     };
                   }});
}

}  // namespace hairdig
