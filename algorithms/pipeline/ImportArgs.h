// The strand-import options several commands share (--units, --up): addImportOptions declares
// them on a subcommand, resolveImport turns them into io's ImportOptions after parsing.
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
  std::string up = "y";
};
void addImportOptions(CLI::App& sub, ImportArgs& args);
ImportOptions resolveImport(const ImportArgs& args);

// Reads a strand file with the import options; rejects a file without any usable strand.
Hairstyle loadStrandsChecked(const std::string& path, const ImportOptions& options);

}  // namespace hairdig
