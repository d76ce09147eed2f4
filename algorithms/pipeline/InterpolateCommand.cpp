// `hairdig interpolate`: 7: interpolate between hairstyles in a compact space. Registered as a planned command (listed in --help, answers
// "not yet available", exit 2) until its pipeline lands; replace addPlannedCommand with the real one.
#include "algorithms/pipeline/CommandTable.h"

namespace hairdig {

void addInterpolateCommand(std::vector<CommandDef>& table) {
  addPlannedCommand(table, "interpolate", "7: interpolate between hairstyles in a compact space (not yet available)");
}

}  // namespace hairdig
