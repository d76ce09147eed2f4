#pragma once
// Paths the tests need (the test data folder, the hairdig binary, the GUI test folders), compiled
// into one small object (tests/TestPaths.cpp) instead of every test object, so that the test
// objects do not depend on where the tree is checked out and ccache can share them between clones.

namespace hairdig::test {

const char* testDataDir();     // tests/data of this checkout
const char* hairdigBinaryPath();  // the built hairdig executable
const char* guiTestOutputDir();   // where GUI tests write screenshots and diffs
const char* guiBaselineDir();     // tests/gui/baselines of this checkout

}  // namespace hairdig::test

#define HAIRDIG_TEST_DATA_DIR (::hairdig::test::testDataDir())
#define HAIRDIG_BINARY (::hairdig::test::hairdigBinaryPath())
#define HAIRDIG_GUI_TEST_OUTPUT_DIR (::hairdig::test::guiTestOutputDir())
#define HAIRDIG_GUI_BASELINE_DIR (::hairdig::test::guiBaselineDir())
