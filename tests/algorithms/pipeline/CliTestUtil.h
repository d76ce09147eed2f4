// Helpers shared by the end-to-end tests of the `hairdig` executable: where the binary is, reading
// a whole file, and running one command line in a folder with stdout/stderr captured.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/wait.h>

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

}  // namespace hairdig::test
