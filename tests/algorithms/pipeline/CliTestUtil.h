// Helpers shared by the end-to-end tests of the `hairdig` executable: where the binary is, reading
// a whole file, and running one command line in a folder with stdout/stderr captured.
#pragma once

#include "TestPaths.h"
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

namespace hairdig::test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

// The binary under test: $HAIRDIG_BINARY (set by CTest), else the path compiled in.
inline std::string hairdigBinary() {
  if (const char* b = std::getenv("HAIRDIG_BINARY")) return b;
  return HAIRDIG_BINARY;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Runs `hairdig --quiet <args>` with `dir` as the working directory; stdout and stderr go to
// dir/stdout.txt and dir/stderr.txt and are returned with the exit code.
inline CliResult runHairdigIn(const std::filesystem::path& dir, const std::string& args) {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  std::string cmd = "cd '";
  cmd += dir.string();
  cmd += "' && '";
  cmd += hairdigBinary();
  cmd += "' --quiet ";
  cmd += args;
  cmd += " >'";
  cmd += out.string();
  cmd += "' 2>'";
  cmd += err.string();
  cmd += "'";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// A fresh working folder per test, named after the prefix, the test and the process, removed
// afterwards; run() executes one command line in it.
class CliFixture : public ::testing::Test {
 protected:
  explicit CliFixture(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           (prefix_ + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "-" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  CliResult run(const std::string& args) { return runHairdigIn(dir_, args); }
  std::filesystem::path path(const std::string& name) const { return dir_ / name; }

  // `synth hairstyle` ground truth written to `name` in the folder.
  void synthHairstyle(const std::string& name, const std::string& preset, int strands, int seed = 3) {
    const CliResult r = run("synth hairstyle --preset " + preset + " --strands " + std::to_string(strands) +
                            " --seed " + std::to_string(seed) + " --out " + name);
    ASSERT_EQ(r.code, 0) << r.err;
  }

  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

}  // namespace hairdig::test
