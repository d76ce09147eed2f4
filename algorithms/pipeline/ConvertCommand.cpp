// `hairdig convert IN OUT [--units --up --out-units --out-up --points N]`: any strand format to
// any other. --units/--up describe IN, --out-units/--out-up OUT (e.g. a cm .abc for Unreal).
// Coordinates are copied bit for bit unless a unit or axis change is needed (see io/StrandIO.h), so
// .data -> .hair -> .data is exact; --points N resamples every strand (as `hairdig resample`).
// --head (a mesh with UVs) gives an .abc groom_root_uv per strand (algorithms/common/GroomRootUV.h);
// the strands then go through millimetres, y up, as every pipeline writes them.
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/HeadArgs.h"
#include "algorithms/pipeline/ImportArgs.h"
#include "algorithms/pipeline/StrandExport.h"

#include "io/StrandIO.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <memory>

namespace hairdig {

void addConvertCommand(std::vector<CommandDef>& table) {
  table.push_back({"convert", "convert strands between .hair .data .obj .usda .abc (and read peers' strand .ply)", [](CLI::App& sub) -> CommandRunner {
                     struct Args {
                       std::string in, out;
                       ImportArgs import;
                       ExportArgs exportArgs;
                       HeadArgs head;
                       std::size_t points = 0;
                     };
                     auto a = std::make_shared<Args>();
                     sub.add_option("IN", a->in, "input strands (.hair .data .obj .abc .ply)")->required()->check(CLI::ExistingFile);
                     sub.add_option("OUT", a->out, "output strands (.hair .data .obj .usda .abc)")->required();
                     addImportOptions(sub, a->import);
                     addExportOptions(sub, a->exportArgs);
                     addResampleOption(sub, a->points);
                     addHeadOptions(sub, a->head);
                     sub.get_option("--head")->description(
                         "head mesh the strands grow on (.obj with vt): its UV under each root becomes the .abc "
                         "groom_root_uv");
                     return [a](CommandContext& ctx) {
                       if (!isStrandFormat(a->out)) throw InputError(a->out + ": unknown output strand format");
                       RunReport::Stage stage(ctx.report, "convert");
                       ctx.progress.report(0, "converting " + a->in);
                       const auto edit = resampleEdit(a->points, stage);
                       if (a->head.given()) {
                         Hairstyle mm = loadHairstyle(a->in, resolveImport(a->import));
                         if (edit) edit(mm);
                         writeStrandsOut(a->out, mm, a->exportArgs, resolveHead(a->head, {&mm, nullptr, ""}).get());
                       } else {
                         convertStrands(a->in, a->out, resolveImport(a->import), resolveExport(a->exportArgs), edit);
                       }
                       ctx.progress.report(1, "converted");
                     };
                   }});
}

}  // namespace hairdig
