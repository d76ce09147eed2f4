#include "algorithms/pipeline/Cli.h"

#include <cstdio>

namespace hairdig {

int runCli(int argc, char** argv) {
  (void)argc;
  (void)argv;
  std::fprintf(stderr, "hairdig: the command line is being built\n");
  return 2;
}

}  // namespace hairdig
