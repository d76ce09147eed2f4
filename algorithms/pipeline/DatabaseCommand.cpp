// `hairdig database`: chapter 5: build a hairstyle database. Registered as a planned command (listed in --help, answers
// "not yet available", exit 2) until its pipeline lands; replace addPlannedCommand with the real one.
#include "algorithms/pipeline/CommandTable.h"

namespace hairdig {

void addDatabaseCommand(std::vector<CommandDef>& table) {
  addPlannedCommand(table, "database", "chapter 5: build a hairstyle database (not yet available)");
}

}  // namespace hairdig
