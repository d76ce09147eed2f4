// The headless command line: parses `hairdig <subcommand> ...` with CLI11 and runs it.
// Returns the process exit code: 0 success, 2 bad input (InputError, bad arguments),
// 1 internal failure. Never constructs a QApplication.
#pragma once

#include <string>

namespace hairdig {

int runCli(int argc, char** argv);
// True when name is a subcommand of the command table ("convert", "synth", ...).
bool isCommandName(const std::string& name);

}  // namespace hairdig
