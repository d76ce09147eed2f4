// The single `hairdig` entry point: with a subcommand it runs headless through the command
// table (no QApplication is ever constructed); without arguments it opens the main window, and
// with only existing files as arguments (`hairdig head.obj strands.hair`, as DCC tools open
// files) it opens the main window with them (a project opens, anything else is imported).
#include "algorithms/pipeline/Cli.h"

#ifdef HAIRDIG_WITH_GUI
#include "gui/Application.h"
#endif

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

// The arguments when every one names an existing file and the first is no command; else empty.
std::vector<std::string> filesToOpen(int argc, char** argv) {
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(argv[i], ec)) return {};
    files.emplace_back(argv[i]);
  }
  if (!files.empty() && hairdig::isCommandName(files.front())) return {};
  return files;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> files = filesToOpen(argc, argv);
  if (argc > 1 && files.empty()) return hairdig::runCli(argc, argv);
#ifdef HAIRDIG_WITH_GUI
  return hairdig::runGui(argc, argv, files);
#else
  std::fprintf(stderr, "hairdig: built without the GUI (HAIRDIG_BUILD_GUI=OFF); see hairdig --help\n");
  return 2;
#endif
}
