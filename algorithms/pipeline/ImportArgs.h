// The strand-import options several commands share (--units, --up, --points-per-strand for the
// peers' strand .ply files, see io/StrandPly.h): addImportOptions declares
// them on a subcommand, resolveImport turns them into io's ImportOptions after parsing. The
// strand-export options of every command that writes strands (--out-units, --out-up: the units
// and up axis of the written file, for Unreal and Maya cm / z up) likewise.
#pragma once

#include "io/StrandIO.h"
#include "model/Hairstyle.h"

#include <string>

namespace CLI {
class App;
}

namespace hairdig {

struct ImportArgs {
  std::string units;   // "", "mm", "cm", "m"
  std::string up;      // "", "y", "z" ("": what the file records, else y)
  std::size_t pointsPerStrand = 0;  // .ply strands of a fixed length (0: the file has strand indices or edges)
};
void addImportOptions(CLI::App& sub, ImportArgs& args);
ImportOptions resolveImport(const ImportArgs& args);

struct ExportArgs {
  std::string units;   // "", "mm", "cm", "m" ("": the format's native units)
  std::string up = "y";
};
void addExportOptions(CLI::App& sub, ExportArgs& args);
ExportOptions resolveExport(const ExportArgs& args);

// Reads a strand file with the import options; rejects a file without any usable strand.
Hairstyle loadStrandsChecked(const std::string& path, const ImportOptions& options);

}  // namespace hairdig
