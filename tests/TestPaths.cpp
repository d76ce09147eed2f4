#include "TestPaths.h"

namespace hairdig::test {

const char* testDataDir() { return HAIRDIG_TEST_PATHS_DATA_DIR; }
const char* hairdigBinaryPath() { return HAIRDIG_TEST_PATHS_BINARY; }
const char* guiTestOutputDir() { return HAIRDIG_TEST_PATHS_GUI_OUTPUT_DIR; }
const char* guiBaselineDir() { return HAIRDIG_TEST_PATHS_GUI_BASELINE_DIR; }

}  // namespace hairdig::test
