// Commands of later issues: they are listed in --help and answer "not yet available" (exit 2)
// until their pipeline lands, so scripts fail loudly instead of silently doing nothing.
#include "algorithms/pipeline/CommandTable.h"

#include "model/Error.h"

#include <CLI/CLI.hpp>

namespace hairdig {

void addPlannedCommand(std::vector<CommandDef>& table, const std::string& name, const std::string& summary) {
  table.push_back({name, summary, [name](CLI::App& sub) -> CommandRunner {
                     sub.allow_extras();
                     return [name](CommandContext&) {
                       throw InputError("'" + name + "' is not yet available in this build of hairdig");
                     };
                   }});
}

}  // namespace hairdig
