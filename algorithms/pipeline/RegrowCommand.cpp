// `hairdig regrow --in hair.vdb --strands N --out strands [--tune KEY=VALUE ...]`: 7.2: strands regrown from the scalp
// through an OpenVDB occupancy + flow volume (as `hairdig volume` writes it).
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/HeadArgs.h"
#include "algorithms/pipeline/StrandExport.h"
#include "algorithms/pipeline/TuneArgs.h"

#include "algorithms/scene/DefaultHead.h"
#include "algorithms/volume/Regrow.h"
#include "algorithms/volume/VolumeOptionRegistry.h"
#include "algorithms/volume/VolumeVdb.h"
#include "io/StrandIO.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <memory>

namespace hairdig {

void addRegrowCommand(std::vector<CommandDef>& table) {
  table.push_back({"regrow", "7.2: regrow strands from the scalp through an OpenVDB occupancy + flow volume",
                   [](CLI::App& sub) -> CommandRunner {
                     struct Args {
                       std::string in, out;
                       RegrowOptions options;
                       HeadArgs head;
                       TuneArgs tune;
                       ExportArgs exportArgs;
                     };
                     auto a = std::make_shared<Args>();
                     sub.add_option("--in", a->in, "OpenVDB volume (grids 'occupancy' and 'flow')")
                         ->required()
                         ->check(CLI::ExistingFile);
                     sub.add_option("--out", a->out, "strands (.hair .data .obj .usda .abc)")->required();
                     addExportOptions(sub, a->exportArgs);
                     sub.add_option("--strands", a->options.strands, "roots sampled on the scalp")->capture_default_str()
                         ->check(CLI::Range(1, 2000000));
                     sub.add_option("--seed", a->options.seed, "scalp sampling seed")->capture_default_str();
                     sub.add_option("--step", a->options.grower.stepMm, "integration step (mm)")->capture_default_str()
                         ->check(CLI::PositiveNumber);
                     sub.add_option("--samples", a->options.grower.resampleTo, "points per output strand")->capture_default_str()
                         ->check(CLI::Range(2, 65535));
                     addHeadOptions(sub, a->head);
                     addTuneOptions(sub, a->tune, registerRegrowOptions);
                     return [a](CommandContext& ctx) {
                       if (!isStrandFormat(a->out)) throw InputError(a->out + ": unknown strand format for --out");
                       HairVolume vol;
                       {
                         RunReport::Stage s(ctx.report, "read");
                         vol = readHairVolumeVdb(a->in);
                         s.set("resolution", std::vector<int>{vol.occupancy.nx(), vol.occupancy.ny(), vol.occupancy.nz()});
                       }
                       const auto head = resolveHead(a->head);
                       RegrowOptions o = a->options;
                       applyTunes(a->tune, registerRegrowOptions, o);
                       if (!a->head.given()) o.headSdf = [](const Vec3f& p) { return defaultHeadSdf(p); };
                       Hairstyle grown;
                       {
                         RunReport::Stage s(ctx.report, "regrow");
                         grown = regrowStrands(vol, *head, o, ctx.progress);
                         s.set("roots", o.strands).set("strands", grown.strandCount()).set("points", grown.pointCount());
                       }
                       if (grown.empty()) throw InputError(a->in + ": no strand could be grown (is the scalp inside the occupancy?)");
                       RunReport::Stage s(ctx.report, "write");
                       writeStrandsOut(a->out, grown, a->exportArgs, head.get());
                     };
                   }});
}

}  // namespace hairdig
