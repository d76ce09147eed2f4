#include "io/json/PipelineJson.h"

#include "io/json/JsonSchema.h"

#include <stdexcept>

namespace hairdig {

namespace {
constexpr const char* kFormat = "hairdig-pipeline";
constexpr int kVersion = 1;
}  // namespace

nlohmann::ordered_json pipelineToJson(const std::vector<PipelineStep>& steps) {
  nlohmann::ordered_json arr = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (steps[i].command.empty()) throw std::invalid_argument("pipeline step " + std::to_string(i) + " has no command");
    nlohmann::ordered_json o;
    o["command"] = steps[i].command;
    o["args"] = steps[i].args;
    arr.push_back(std::move(o));
  }
  return arr;
}

std::vector<PipelineStep> pipelineFromJson(const JsonCursor& array) {
  std::vector<PipelineStep> out;
  for (std::size_t i = 0, n = array.size(); i < n; ++i) {
    const JsonCursor s = array[i];
    s.allowOnly({"command", "args"});
    PipelineStep step;
    step.command = s["command"].string();
    if (step.command.empty()) s["command"].fail("the command must not be empty");
    const JsonCursor args = s["args"];
    for (std::size_t j = 0, m = args.size(); j < m; ++j) step.args.push_back(args[j].string());
    out.push_back(std::move(step));
  }
  return out;
}

std::vector<PipelineStep> readPipelineJson(const std::string& path) {
  const nlohmann::json doc = readJsonFile(path);
  const JsonCursor root(doc, path);
  root.allowOnly({"format", "version", "steps"});
  root.requireFormat(kFormat, kVersion);
  return pipelineFromJson(root["steps"]);
}

void writePipelineJson(const std::string& path, const std::vector<PipelineStep>& steps) {
  nlohmann::ordered_json doc;
  doc["format"] = kFormat;
  doc["version"] = kVersion;
  try {
    doc["steps"] = pipelineToJson(steps);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  writeJsonFile(path, doc);
}

}  // namespace hairdig
