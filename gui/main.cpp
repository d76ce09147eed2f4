// The single `hairdig` entry point: with a subcommand it runs headless through the command
// table (no QApplication is ever constructed); without arguments it opens the main window.
#include "algorithms/pipeline/Cli.h"

#ifdef HAIRDIG_WITH_GUI
#include "gui/Application.h"
#endif

#include <cstdio>

int main(int argc, char** argv) {
  if (argc > 1) return hairdig::runCli(argc, argv);
#ifdef HAIRDIG_WITH_GUI
  return hairdig::runGui(argc, argv);
#else
  std::fprintf(stderr, "hairdig: built without the GUI (HAIRDIG_BUILD_GUI=OFF); see hairdig --help\n");
  return 2;
#endif
}
