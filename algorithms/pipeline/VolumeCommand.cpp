// `hairdig volume`: 1.2.3/7.2: occupancy and flow volumes as OpenVDB. Registered as a planned command (listed in --help, answers
// "not yet available", exit 2) until its pipeline lands; replace addPlannedCommand with the real one.
#include "algorithms/pipeline/CommandTable.h"

namespace hairdig {

void addVolumeCommand(std::vector<CommandDef>& table) {
  addPlannedCommand(table, "volume", "1.2.3/7.2: occupancy and flow volumes as OpenVDB (not yet available)");
}

}  // namespace hairdig
