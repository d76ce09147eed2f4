// RunReport: per-stage timings and counts of one headless run, written by `--report FILE` as
// {"command": "...", "stages": [{"name": "...", "seconds": 0.0, ...counts}], "total_seconds": 0.0}.
// It also remembers the stage an exception left (failedStage), so the CLI can say where an
// internal error happened ("internal error in stage 'write' (after 'patching'): writing ...").
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <string>
#include <vector>

namespace hairdig {

class RunReport {
 public:
  explicit RunReport(std::string command = {});

  // Times one stage from construction to destruction; counts become keys of the stage object.
  class Stage {
   public:
    Stage(RunReport& report, std::string name);
    ~Stage();
    Stage(const Stage&) = delete;
    Stage& operator=(const Stage&) = delete;
    template <typename T>
    Stage& set(const std::string& key, const T& value) {
      entry_[key] = value;
      return *this;
    }

   private:
    RunReport& report_;
    nlohmann::ordered_json entry_;
    std::chrono::steady_clock::time_point start_;
    int uncaught_ = 0;
  };

  void setCommand(std::string c) { command_ = std::move(c); }
  const std::string& command() const { return command_; }
  // Stages of a nested run (`hairdig run` executes several commands) are prefixed "step/".
  void absorb(const RunReport& nested, const std::string& prefix);
  nlohmann::ordered_json toJson() const;
  void write(const std::string& path) const;   // atomic
  double elapsedSeconds() const;
  // "stage 'S'" or "stage 'S' (after 'P')" for the innermost stage an exception unwound through
  // (P: the stage completed before it); empty when none did.
  const std::string& failedStage() const { return failedStage_; }
  const std::vector<nlohmann::ordered_json>& stages() const { return stages_; }

 private:
  std::string command_;
  std::vector<nlohmann::ordered_json> stages_;
  std::chrono::steady_clock::time_point start_;
  std::string failedStage_;
};

}  // namespace hairdig
