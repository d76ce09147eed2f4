// `hairdig regrow`: 7.2: regrow strands from a volume. Registered as a planned command (listed in --help, answers
// "not yet available", exit 2) until its pipeline lands; replace addPlannedCommand with the real one.
#include "algorithms/pipeline/CommandTable.h"

namespace hairdig {

void addRegrowCommand(std::vector<CommandDef>& table) {
  addPlannedCommand(table, "regrow", "7.2: regrow strands from a volume (not yet available)");
}

}  // namespace hairdig
