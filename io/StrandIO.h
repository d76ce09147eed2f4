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
// Exporters write a format's native units (.abc cm as Unreal and Maya expect, .data m, others mm)
// unless ExportOptions say otherwise (`--out-units`, `--out-up`); `up = Z` rotates hairdig's y-up
// strands to z up ((x, y, z) -> (x, -z, y), the inverse of the import rotation), which only the
// formats that record an up axis accept (.abc hairdig_up, .usda upAxis). A recorded up axis is
// applied on reading unless --up is given, so what one writes the other reads back.
#pragma once

#include "io/AlembicCurves.h"
#include "io/StrandFile.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace hairdig {

// Reads by extension (.hair .data .obj .abc .ply); raw coordinates as stored. plyPointsPerStrand:
// the fixed strand length of a .ply without strand indices or edges (0: the file must say).
StrandFile readStrandFile(const std::string& path, std::size_t plyPointsPerStrand = 0);
// Writes raw coordinates (in `units`, with `up` up) by extension (.hair .data .obj .usda .abc),
// recording the units where the format can; .data has fixed metres, so other units are scaled to
// metres (in double). up = Z is refused (InputError) by the formats that cannot record it.
void writeStrandFile(const std::string& path, const Hairstyle& hs, LengthUnit units, UpAxis up = UpAxis::Y);

struct ImportOptions {
  std::optional<LengthUnit> units;  // overrides what the file records and the format preset
  std::optional<UpAxis> up;         // overrides what the file records (else y); Z: rotated to y-up
  std::size_t pointsPerStrand = 0;  // .ply only: strands of this many points each (0: from the file)
};

struct ExportOptions {
  std::optional<LengthUnit> units;  // the file's units (default: nativeUnits(path)); .data only m
  UpAxis up = UpAxis::Y;            // Z: written z up (.abc and .usda only, recorded)
  GroomAttributes groom;            // .abc only: groom_guide / groom_root_uv / groom_group_id per strand
};

// Reads and converts to hairdig millimetres, y up (thickness scales with the points).
Hairstyle loadHairstyle(const std::string& path, const ImportOptions& options = {});
// The units saveHairstyle writes by default: .abc cm, .data m, others mm.
LengthUnit nativeUnits(const std::string& path);
// Writes a millimetre y-up style in options.units (default: the native units) and options.up,
// recorded in the file. InputError for a combination the format cannot record.
void saveHairstyle(const std::string& path, const Hairstyle& mm, const ExportOptions& options = {});
// Any strand format to any other (see the rule above); `edit`, when given, changes the strands
// between reading and writing (e.g. resampling, which does not depend on units or axes).
void convertStrands(const std::string& in, const std::string& out, const ImportOptions& options,
                    const std::function<void(Hairstyle&)>& edit = {});
// The same with output units / up axis; without any (`exportOptions` default) it is the above.
void convertStrands(const std::string& in, const std::string& out, const ImportOptions& options,
                    const ExportOptions& exportOptions, const std::function<void(Hairstyle&)>& edit = {});

// Millimetre y-up strands in `to` units with `up` up (the inverse of convertUnits), in double.
Hairstyle toFileFrame(const Hairstyle& mm, LengthUnit to, UpAxis up);

// Converts raw coordinates from `from` units / `up` axis to `to` units, y up, in double precision.
// A no-op (bitwise) when from == to and up == Y.
Hairstyle convertUnits(const Hairstyle& raw, LengthUnit from, LengthUnit to, UpAxis up = UpAxis::Y);

bool isStrandFormat(const std::string& path);
std::vector<std::string> strandReadExtensions();   // ".hair", ".data", ".obj", ".abc", ".ply"
std::vector<std::string> strandWriteExtensions();  // ".hair", ".data", ".obj", ".usda", ".abc"

}  // namespace hairdig
