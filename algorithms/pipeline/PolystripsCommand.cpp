// `hairdig polystrips`: 6.3: strands to textured polygon strips. Registered as a planned command (listed in --help, answers
// "not yet available", exit 2) until its pipeline lands; replace addPlannedCommand with the real one.
#include "algorithms/pipeline/CommandTable.h"

namespace hairdig {

void addPolystripsCommand(std::vector<CommandDef>& table) {
  addPlannedCommand(table, "polystrips", "6.3: strands to textured polygon strips (not yet available)");
}

}  // namespace hairdig
