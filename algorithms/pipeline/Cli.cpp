#include "algorithms/pipeline/Cli.h"

#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/ConsoleProgress.h"
#include "model/Error.h"
#include "model/Log.h"

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

#ifndef HAIRDIG_VERSION
#define HAIRDIG_VERSION "dev"
#endif

namespace hairdig {

const std::vector<CommandDef>& commandTable() {
  static const std::vector<CommandDef> table = [] {
    std::vector<CommandDef> t;
    addDemoCommand(t);
    addSynthCommand(t);
    addSimulateDbCommand(t);
    addCaptureCommand(t);
    addBraidCommand(t);
    addSingleViewCommand(t);
    addDatabaseCommand(t);
    addVolumeCommand(t);
    addRegrowCommand(t);
    addPolystripsCommand(t);
    addInterpolateCommand(t);
    addEvalCommand(t);
    addConvertCommand(t);
    addResampleCommand(t);
    addDensifyCommand(t);
    addRunCommand(t);
    return t;
  }();
  return table;
}

namespace {

// Parses and runs one command line. `parent` is set for the steps of `hairdig run`: they share
// its progress bar and their stages are appended to its report.
int runArguments(std::vector<std::string> args, CommandContext* parent) {
  CLI::App app{"hairdig: data-driven 3D hair digitization (Hu 2019). Run without arguments to open the GUI.",
               "hairdig"};
  app.set_version_flag("--version", std::string("hairdig ") + HAIRDIG_VERSION);
  app.require_subcommand(1);
  app.fallthrough();
  std::string reportPath;
  int threads = 0;
  bool quiet = false;
  bool verbose = false;
  app.add_option("--report", reportPath, "write per-stage timings and counts as JSON to FILE")->type_name("FILE");
  app.add_option("--threads", threads, "worker threads (default: all cores); results do not depend on it")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet,-q", quiet, "no progress bar");
  app.add_flag("--verbose,-v", verbose, "debug log messages");

  CommandRunner chosen;
  std::string chosenName;
  for (const auto& def : commandTable()) {
    CLI::App* sub = app.add_subcommand(def.name, def.summary);
    sub->fallthrough();
    CommandRunner runner = def.configure(*sub);
    sub->callback([&chosen, &chosenName, runner, name = def.name] {
      chosen = runner;
      chosenName = name;
    });
  }

  // A first word that is neither an option nor a command is a typo: say so plainly.
  if (!args.empty() && !args.front().empty() && args.front()[0] != '-') {
    bool known = false;
    for (const auto& def : commandTable()) known = known || def.name == args.front();
    if (!known) {
      std::fprintf(stderr, "hairdig: unknown command '%s'; see hairdig --help\n", args.front().c_str());
      return 2;
    }
  }
  try {
    std::reverse(args.begin(), args.end());   // CLI11 takes a vector in reverse order
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);   // prints help/version to stdout or the error to stderr
    return code == 0 ? 0 : 2;
  }
  if (!chosen) return 2;

  if (verbose) setLogLevel(LogLevel::Debug);
  std::optional<tbb::global_control> threadLimit;
  if (threads > 0) threadLimit.emplace(tbb::global_control::max_allowed_parallelism, std::size_t(threads));

  std::optional<ConsoleProgress> ownProgress;
  if (!parent) {
    installInterruptHandler();
    ownProgress.emplace(quiet);
  }
  Progress& progress = parent ? parent->progress : static_cast<Progress&>(*ownProgress);
  auto finishBar = [&] {
    if (ownProgress) ownProgress->finish();
  };
  RunReport report(chosenName);
  CommandContext ctx{progress, report};
  int code = 0;
  try {
    chosen(ctx);
  } catch (const InputError& e) {
    finishBar();
    std::fprintf(stderr, "hairdig %s: error: %s\n", chosenName.c_str(), e.what());
    code = 2;
  } catch (const CancelledError&) {
    finishBar();
    std::fprintf(stderr, "hairdig %s: cancelled\n", chosenName.c_str());
    code = 130;
  } catch (const std::exception& e) {
    finishBar();
    const std::string where = report.failedStage().empty() ? "" : " in " + report.failedStage();
    std::fprintf(stderr, "hairdig %s: internal error%s: %s\n", chosenName.c_str(), where.c_str(), e.what());
    code = 1;
  }
  finishBar();
  if (parent) parent->report.absorb(report, chosenName);
  if (!reportPath.empty()) {
    try {
      report.write(reportPath);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "hairdig: cannot write report: %s\n", e.what());
      if (code == 0) code = 1;
    }
  }
  return code;
}

}  // namespace

bool isCommandName(const std::string& name) {
  for (const auto& def : commandTable())
    if (def.name == name) return true;
  return false;
}

int runCommandStep(const std::vector<std::string>& args, CommandContext& parent) {
  return runArguments(args, &parent);
}

int runCli(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
  return runArguments(std::move(args), nullptr);
}

}  // namespace hairdig
