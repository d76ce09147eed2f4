// Commands of later issues: they are listed in --help and answer "not yet available" (exit 2)
// until their pipeline lands, so scripts fail loudly instead of silently doing nothing.
#include "algorithms/pipeline/CommandTable.h"

#include "model/Error.h"

#include <CLI/CLI.hpp>

namespace hairdig {

void addPlannedCommands(std::vector<CommandDef>& table) {
  struct Planned {
    const char* name;
    const char* summary;
  };
  static const Planned planned[] = {
      {"capture", "chapter 3: strands from a point cloud with simulated examples (not yet available)"},
      {"braid", "chapter 4: braid capture with procedural patches (not yet available)"},
      {"single-view", "chapter 5: strands from one photo and strokes (not yet available)"},
      {"database", "chapter 5: build a hairstyle database (not yet available)"},
      {"volume", "1.2.3/7.2: occupancy and flow volumes as OpenVDB (not yet available)"},
      {"regrow", "7.2: regrow strands from a volume (not yet available)"},
      {"polystrips", "6.3: strands to textured polygon strips (not yet available)"},
      {"interpolate", "7: interpolate between hairstyles in a compact space (not yet available)"},
  };
  for (const auto& p : planned) {
    table.push_back({p.name, p.summary, [name = std::string(p.name)](CLI::App& sub) -> CommandRunner {
                       sub.allow_extras();
                       return [name](CommandContext&) {
                         throw InputError("'" + name + "' is not yet available in this build of hairdig");
                       };
                     }});
  }
}

}  // namespace hairdig
