// `hairdig run pipeline.json`: scripted headless regression. Runs the steps of a pipeline file
// (as the GUI's "Save pipeline" writes it) in order, through the same command table as the
// command line. Relative paths in the steps resolve against the pipeline file's folder, so a
// script and its data move together. Stops at the first failing step with its exit code.
#include "algorithms/pipeline/CommandTable.h"

#include "io/json/PipelineJson.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>

namespace hairdig {
namespace {

class ScopedWorkingDirectory {
 public:
  explicit ScopedWorkingDirectory(const std::filesystem::path& dir) : previous_(std::filesystem::current_path()) {
    if (!dir.empty()) std::filesystem::current_path(dir);
  }
  ~ScopedWorkingDirectory() {
    std::error_code ec;
    std::filesystem::current_path(previous_, ec);
  }

 private:
  std::filesystem::path previous_;
};

}  // namespace

void addRunCommand(std::vector<CommandDef>& table) {
  table.push_back({"run", "run a pipeline script (.json) headless, step by step", [](CLI::App& sub) -> CommandRunner {
                     auto path = std::make_shared<std::string>();
                     sub.add_option("PIPELINE", *path, "pipeline script (.json)")->required()->check(CLI::ExistingFile);
                     return [path](CommandContext& ctx) {
                       const auto steps = readPipelineJson(*path);
                       if (steps.empty()) throw InputError(*path + ": the pipeline has no steps");
                       for (const auto& step : steps) {
                         if (step.command == "run")
                           throw InputError(*path + ": a pipeline may not run another pipeline (step 'run')");
                       }
                       const auto dir = std::filesystem::absolute(*path).parent_path();
                       ScopedWorkingDirectory cwd(dir);
                       for (std::size_t i = 0; i < steps.size(); ++i) {
                         std::vector<std::string> args{steps[i].command};
                         args.insert(args.end(), steps[i].args.begin(), steps[i].args.end());
                         SubProgress sp(ctx.progress, double(i) / steps.size(), double(i + 1) / steps.size(),
                                        "step " + std::to_string(i + 1) + "/" + std::to_string(steps.size()));
                         CommandContext stepCtx{sp, ctx.report};
                         const int code = runCommandStep(args, stepCtx);
                         if (code != 0) {
                           std::string msg = *path + ": step " + std::to_string(i + 1) + " ('" + steps[i].command +
                                             "') failed with exit code " + std::to_string(code);
                           if (code == 130) throw CancelledError();
                           if (code == 2) throw InputError(msg);
                           throw std::runtime_error(msg);
                         }
                       }
                     };
                   }});
}

}  // namespace hairdig
