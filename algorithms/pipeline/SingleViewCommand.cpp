// `hairdig single-view`: chapter 5: strands from one photo and strokes. Registered as a planned command (listed in --help, answers
// "not yet available", exit 2) until its pipeline lands; replace addPlannedCommand with the real one.
#include "algorithms/pipeline/CommandTable.h"

namespace hairdig {

void addSingleViewCommand(std::vector<CommandDef>& table) {
  addPlannedCommand(table, "single-view", "chapter 5: strands from one photo and strokes (not yet available)");
}

}  // namespace hairdig
