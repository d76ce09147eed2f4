// The headless command table: one entry per `hairdig <command>`. The CLI, `hairdig run`
// pipeline scripts and (later) GUI actions all dispatch through it, so a step recorded in the
// GUI replays headless with the same arguments.
//
// A command's configure() declares its options on a CLI11 subcommand and returns the function
// that runs it once parsing succeeded. Commands report progress through ctx.progress, record
// stages in ctx.report, and signal bad input by throwing InputError (exit 2).
#pragma once

#include "algorithms/pipeline/RunReport.h"
#include "model/Hairstyle.h"
#include "model/Progress.h"

#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace hairdig {

struct CommandContext {
  Progress& progress;
  RunReport& report;
};

using CommandRunner = std::function<void(CommandContext&)>;

struct CommandDef {
  std::string name;
  std::string summary;
  std::function<CommandRunner(CLI::App& sub)> configure;
};

// Runs one step ("synth", "hairstyle", ...) inside a running command: shares its progress and
// appends its stages to the parent's report. Returns the step's exit code (0, 1, 2 or 130).
int runCommandStep(const std::vector<std::string>& args, CommandContext& parent);

// Every command, in the order `hairdig --help` lists them.
const std::vector<CommandDef>& commandTable();

// Registration functions, one per command family (defined next to the commands).
void addSynthCommand(std::vector<CommandDef>& table);
void addEvalCommand(std::vector<CommandDef>& table);
void addConvertCommand(std::vector<CommandDef>& table);
void addDemoCommand(std::vector<CommandDef>& table);
void addRunCommand(std::vector<CommandDef>& table);
void addSimulateDbCommand(std::vector<CommandDef>& table);
void addCaptureCommand(std::vector<CommandDef>& table);
void addBraidCommand(std::vector<CommandDef>& table);
void addSingleViewCommand(std::vector<CommandDef>& table);
void addDatabaseCommand(std::vector<CommandDef>& table);
void addVolumeCommand(std::vector<CommandDef>& table);
void addRegrowCommand(std::vector<CommandDef>& table);
void addPolystripsCommand(std::vector<CommandDef>& table);
void addInterpolateCommand(std::vector<CommandDef>& table);
void addResampleCommand(std::vector<CommandDef>& table);
void addDensifyCommand(std::vector<CommandDef>& table);
// `--points N` of resample and convert, and the edit that applies it (none for 0), recording
// strands / points_in / points_out in the stage (ResampleCommand.cpp).
void addResampleOption(CLI::App& sub, std::size_t& points);
std::function<void(Hairstyle&)> resampleEdit(std::size_t points, RunReport::Stage& stage);
// A command of a later issue: listed in --help, fails with "not yet available" (exit 2).
void addPlannedCommand(std::vector<CommandDef>& table, const std::string& name, const std::string& summary);

}  // namespace hairdig
