// `hairdig capture`: chapter 3: strands from a point cloud with simulated examples. Registered as a planned command (listed in --help, answers
// "not yet available", exit 2) until its pipeline lands; replace addPlannedCommand with the real one.
#include "algorithms/pipeline/CommandTable.h"

namespace hairdig {

void addCaptureCommand(std::vector<CommandDef>& table) {
  addPlannedCommand(table, "capture", "chapter 3: strands from a point cloud with simulated examples (not yet available)");
}

}  // namespace hairdig
