// `hairdig volume --in strands --out hair.vdb [--res 128,192,128] [--tune KEY=VALUE ...]`: the volumetric hair
// representation of 1.2.3 / 7.2 (occupancy from the closed outer hair surface, flow field from the
// strands' tangents diffused into the volume) written as OpenVDB (algorithms/volume/).
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/ImportArgs.h"
#include "algorithms/pipeline/TuneArgs.h"

#include "algorithms/common/HairVolume.h"
#include "algorithms/volume/VolumeOptionRegistry.h"
#include "algorithms/volume/VolumeVdb.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <memory>
#include <sstream>

namespace hairdig {

namespace {

Eigen::Vector3i parseResolution(const std::string& text) {
  Eigen::Vector3i r;
  std::istringstream in(text);
  char c1 = 0, c2 = 0;
  if (!(in >> r.x() >> c1 >> r.y() >> c2 >> r.z()) || c1 != ',' || c2 != ',' || !(in >> std::ws).eof())
    throw InputError("--res: expected three comma-separated cell counts like 128,192,128, got '" + text + "'");
  return r;
}

}  // namespace

void addVolumeCommand(std::vector<CommandDef>& table) {
  table.push_back({"volume", "1.2.3/7.2: occupancy and flow volumes of a hairstyle as OpenVDB",
                   [](CLI::App& sub) -> CommandRunner {
                     struct Args {
                       std::string in, out, res = "128,192,128";
                       HairVolumeOptions options;
                       ImportArgs import;
                       TuneArgs tune;
                     };
                     auto a = std::make_shared<Args>();
                     sub.add_option("--in", a->in, "strands (.hair .data .obj)")->required()->check(CLI::ExistingFile);
                     sub.add_option("--out", a->out, "OpenVDB file (.vdb) with grids 'occupancy' and 'flow'")->required();
                     sub.add_option("--res", a->res, "cells along x,y,z over the standard hair box")->capture_default_str();
                     sub.add_option("--closing-radius", a->options.closingRadiusMm,
                                    "ball radius (mm) of the morphological closing of the strands")->capture_default_str();
                     sub.add_option("--surface-offset", a->options.surfaceOffsetMm,
                                    "the surface lies this far (mm) outside the outermost strands")->capture_default_str();
                     addImportOptions(sub, a->import);
                     addTuneOptions(sub, a->tune, registerHairVolumeOptions);
                     return [a](CommandContext& ctx) {
                       a->options.resolution = parseResolution(a->res);
                       applyTunes(a->tune, registerHairVolumeOptions, a->options);
                       Hairstyle hair;
                       {
                         RunReport::Stage s(ctx.report, "load");
                         hair = loadStrandsChecked(a->in, resolveImport(a->import));
                         s.set("strands", hair.strandCount());
                       }
                       HairVolume vol;
                       {
                         RunReport::Stage s(ctx.report, "volume");
                         vol = buildHairVolume(hair, a->options, ctx.progress);
                         std::size_t occupied = 0;
                         for (float v : vol.occupancy.data()) occupied += v >= 0.5f;
                         s.set("resolution", std::vector<int>{vol.occupancy.nx(), vol.occupancy.ny(), vol.occupancy.nz()})
                             .set("voxel_mm", vol.occupancy.voxelSize())
                             .set("occupied_cells", occupied);
                       }
                       RunReport::Stage s(ctx.report, "write");
                       writeHairVolumeVdb(a->out, vol);
                     };
                   }});
}

}  // namespace hairdig
