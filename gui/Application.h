// Starts the Qt application and the main window, opening `files` in it once it shows (a single
// .hairdig project opens, other files are imported as by File > Open); returns the exit code of
// the event loop.
#pragma once

#include <string>
#include <vector>

namespace hairdig {

int runGui(int argc, char** argv, const std::vector<std::string>& files = {});

}  // namespace hairdig
