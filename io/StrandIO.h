// StrandIO: strand files by extension (.hair, .data, .obj polylines, .abc Alembic curves
// read/write; .usda write only; .ply strands of the research peers read only, see io/StrandPly.h),
// and the import/export conventions: hairdig works in millimetres with y up; importers take the
// units from the options, else from what the file records, else the format preset (.data =
// metres, .abc = cm, others mm), and `up = Z` rotates z-up data to y-up ((x, y, z) -> (x, z, -y), a right-
// handed rotation of -90 degrees about x).
// convertStrands keeps the input's raw float coordinates and units whenever the output format can
// record units (.hair info field, .usda metersPerUnit, .obj comment, .abc archive metadata); it scales (in double) only
// when the output has fixed units (.data = metres) or units/up were given, so .data -> .hair ->
// .data is bitwise exact.
#pragma once

#include "io/StrandFile.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hairdig {

// Reads by extension (.hair .data .obj .abc .ply); raw coordinates as stored. plyPointsPerStrand:
// the fixed strand length of a .ply without strand indices or edges (0: the file must say).
StrandFile readStrandFile(const std::string& path, std::size_t plyPointsPerStrand = 0);
// Writes raw coordinates (in `units`) by extension (.hair .data .obj .usda .abc), recording the units
// where the format can; .data has fixed metres, so other units are scaled to metres (in double).
void writeStrandFile(const std::string& path, const Hairstyle& hs, LengthUnit units);

struct ImportOptions {
  std::optional<LengthUnit> units;  // overrides what the file records and the format preset
  UpAxis up = UpAxis::Y;            // Z: the file is z-up and gets rotated to y-up
  std::size_t pointsPerStrand = 0;  // .ply only: strands of this many points each (0: from the file)
};

// Reads and converts to hairdig millimetres, y up (thickness scales with the points).
Hairstyle loadHairstyle(const std::string& path, const ImportOptions& options = {});
// Writes a millimetre y-up style in the format's native units (.data metres; .abc cm as Unreal
// and Maya expect; others mm; recorded).
void saveHairstyle(const std::string& path, const Hairstyle& mm);
// Any strand format to any other (see the rule above); `edit`, when given, changes the strands
// between reading and writing (e.g. resampling, which does not depend on units or axes).
void convertStrands(const std::string& in, const std::string& out, const ImportOptions& options,
                    const std::function<void(Hairstyle&)>& edit = {});

// Converts raw coordinates from `from` units / `up` axis to `to` units, y up, in double precision.
// A no-op (bitwise) when from == to and up == Y.
Hairstyle convertUnits(const Hairstyle& raw, LengthUnit from, LengthUnit to, UpAxis up = UpAxis::Y);

bool isStrandFormat(const std::string& path);
std::vector<std::string> strandReadExtensions();   // ".hair", ".data", ".obj", ".abc", ".ply"
std::vector<std::string> strandWriteExtensions();  // ".hair", ".data", ".obj", ".usda", ".abc"

}  // namespace hairdig
