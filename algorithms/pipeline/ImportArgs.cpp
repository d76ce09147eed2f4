#include "algorithms/pipeline/ImportArgs.h"

#include "model/Error.h"

#include <CLI/CLI.hpp>

namespace hairdig {

void addImportOptions(CLI::App& sub, ImportArgs& args) {
  sub.add_option("--units", args.units,
                 "units of the input strands (default: what the file records, else the format preset: "
                 ".data metres, others mm)")
      ->check(CLI::IsMember({"mm", "cm", "m"}));
  sub.add_option("--up", args.up, "up axis of the input strands")->check(CLI::IsMember({"y", "z"}))->capture_default_str();
  sub.add_option("--points-per-strand", args.pointsPerStrand,
                 "strand .ply without strand indices or edges (GaussianHaircut, HAAR: 100): every N consecutive "
                 "vertices are one strand")
      ->check(CLI::Range(std::size_t(2), std::size_t(1) << 20));
}

ImportOptions resolveImport(const ImportArgs& args) {
  ImportOptions o;
  if (!args.units.empty()) {
    LengthUnit u;
    if (!parseLengthUnit(args.units, u)) throw InputError("--units: unknown unit '" + args.units + "'");
    o.units = u;
  }
  if (!parseUpAxis(args.up, o.up)) throw InputError("--up: unknown axis '" + args.up + "'");
  o.pointsPerStrand = args.pointsPerStrand;
  return o;
}

Hairstyle loadStrandsChecked(const std::string& path, const ImportOptions& options) {
  Hairstyle h = loadHairstyle(path, options);
  std::size_t usable = 0;
  for (std::size_t i = 0; i < h.strandCount(); ++i) usable += h.strandSize(i) >= 2;
  if (usable == 0) throw InputError(path + ": contains no strand with two or more points");
  return h;
}

}  // namespace hairdig
