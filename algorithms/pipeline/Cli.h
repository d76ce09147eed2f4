// The headless command line: parses `hairdig <subcommand> ...` with CLI11 and runs it.
// Returns the process exit code: 0 success, 2 bad input (InputError, bad arguments),
// 1 internal failure. Never constructs a QApplication.
#pragma once

namespace hairdig {

int runCli(int argc, char** argv);

}  // namespace hairdig
