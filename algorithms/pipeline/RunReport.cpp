#include "algorithms/pipeline/RunReport.h"

#include "io/AtomicFile.h"

#include <exception>

namespace hairdig {

RunReport::RunReport(std::string command) : command_(std::move(command)), start_(std::chrono::steady_clock::now()) {}

RunReport::Stage::Stage(RunReport& report, std::string name)
    : report_(report), start_(std::chrono::steady_clock::now()), uncaught_(std::uncaught_exceptions()) {
  entry_["name"] = std::move(name);
  entry_["seconds"] = 0.0;
}

RunReport::Stage::~Stage() {
  entry_["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (std::uncaught_exceptions() > uncaught_ && report_.failedStage_.empty()) {
    report_.failedStage_ = "stage '" + entry_["name"].get<std::string>() + "'";
    if (!report_.stages_.empty())
      report_.failedStage_ += " (after '" + report_.stages_.back()["name"].get<std::string>() + "')";
  }
  report_.stages_.push_back(std::move(entry_));
}

void RunReport::absorb(const RunReport& nested, const std::string& prefix) {
  for (auto s : nested.stages_) {
    s["name"] = prefix + "/" + s["name"].get<std::string>();
    stages_.push_back(std::move(s));
  }
}

double RunReport::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

nlohmann::ordered_json RunReport::toJson() const {
  nlohmann::ordered_json j;
  j["command"] = command_;
  j["stages"] = nlohmann::ordered_json::array();
  for (const auto& s : stages_) j["stages"].push_back(s);
  j["total_seconds"] = elapsedSeconds();
  return j;
}

void RunReport::write(const std::string& path) const { writeFileAtomically(path, toJson().dump(2) + "\n"); }

}  // namespace hairdig
