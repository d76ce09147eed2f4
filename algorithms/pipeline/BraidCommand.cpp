// `hairdig braid`: chapter 4: braid capture with procedural patches. Registered as a planned command (listed in --help, answers
// "not yet available", exit 2) until its pipeline lands; replace addPlannedCommand with the real one.
#include "algorithms/pipeline/CommandTable.h"

namespace hairdig {

void addBraidCommand(std::vector<CommandDef>& table) {
  addPlannedCommand(table, "braid", "chapter 4: braid capture with procedural patches (not yet available)");
}

}  // namespace hairdig
