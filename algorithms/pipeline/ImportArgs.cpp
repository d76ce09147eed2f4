#include "algorithms/pipeline/ImportArgs.h"

#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <optional>

namespace hairdig {

namespace {

// "" -> nullopt; else the unit, or InputError naming the option.
std::optional<LengthUnit> optionalUnit(const std::string& value, const char* option) {
  if (value.empty()) return std::nullopt;
  LengthUnit u;
  if (!parseLengthUnit(value, u)) throw InputError(std::string(option) + ": unknown unit '" + value + "'");
  return u;
}

}  // namespace

void addImportOptions(CLI::App& sub, ImportArgs& args) {
  sub.add_option("--units", args.units,
                 "units of the input strands (default: what the file records, else the format preset: "
                 ".data metres, .abc cm, others mm)")
      ->check(CLI::IsMember({"mm", "cm", "m"}));
  sub.add_option("--up", args.up, "up axis of the input strands (default: what the file records, else y)")
      ->check(CLI::IsMember({"y", "z"}));
  sub.add_option("--points-per-strand", args.pointsPerStrand,
                 "strand .ply without strand indices or edges (GaussianHaircut, HAAR: 100): every N consecutive "
                 "vertices are one strand")
      ->check(CLI::Range(std::size_t(2), std::size_t(1) << 20));
}

ImportOptions resolveImport(const ImportArgs& args) {
  ImportOptions o;
  o.units = optionalUnit(args.units, "--units");
  if (!args.up.empty()) {
    UpAxis up;
    if (!parseUpAxis(args.up, up)) throw InputError("--up: unknown axis '" + args.up + "'");
    o.up = up;
  }
  o.pointsPerStrand = args.pointsPerStrand;
  return o;
}

void addExportOptions(CLI::App& sub, ExportArgs& args) {
  sub.add_option("--out-units", args.units,
                 "units of the written strands, recorded in the file (default: .abc cm as Unreal and Maya expect, "
                 ".data m, others mm)")
      ->check(CLI::IsMember({"mm", "cm", "m"}));
  sub.add_option("--out-up", args.up, "up axis of the written strands (z: .abc and .usda only, recorded)")
      ->check(CLI::IsMember({"y", "z"}))
      ->capture_default_str();
}

ExportOptions resolveExport(const ExportArgs& args) {
  ExportOptions o;
  o.units = optionalUnit(args.units, "--out-units");
  if (!parseUpAxis(args.up, o.up)) throw InputError("--out-up: unknown axis '" + args.up + "'");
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
