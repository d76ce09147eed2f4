// PipelineStepBuilder: a pipeline step (`hairdig run` script entry) built from the command table's
// own option definitions. The desktop application records what it ran as such steps; building
// them here, rather than typing "--flag" strings in gui/, means a renamed or removed option fails
// at the place that records the step (std::invalid_argument naming the command and the option),
// not later when a TD replays the script.
//
// Names are given without the leading dashes ("photo" for --photo). set() requires an option that
// takes a value, flag() one that takes none; numbers are formatted so that a float survives the
// round trip (pipelineArgument). An option whose value equals its declared default is still
// written: a script says everything it depends on.
#pragma once

#include "model/Document.h"

#include <concepts>
#include <memory>
#include <string>

namespace hairdig {

class PipelineStepBuilder {
 public:
  // command: an entry of commandTable() ("single-view"); subcommand: its subcommand, if it has
  // them ("hairstyle" of "synth"). Throws std::invalid_argument for unknown names.
  explicit PipelineStepBuilder(const std::string& command, const std::string& subcommand = {});
  ~PipelineStepBuilder();
  PipelineStepBuilder(const PipelineStepBuilder&) = delete;
  PipelineStepBuilder& operator=(const PipelineStepBuilder&) = delete;

  PipelineStepBuilder& set(const std::string& name, const std::string& value);
  PipelineStepBuilder& set(const std::string& name, const char* value) { return set(name, std::string(value)); }
  PipelineStepBuilder& set(const std::string& name, double value);
  PipelineStepBuilder& set(const std::string& name, float value) { return set(name, double(value)); }
  template <std::integral T>
    requires(!std::same_as<T, bool>)
  PipelineStepBuilder& set(const std::string& name, T value) {
    return setRaw(name, std::to_string(value));
  }
  // Adds the flag when `on`.
  PipelineStepBuilder& flag(const std::string& name, bool on = true);

  // The default the command declares for an option (empty when it declares none).
  std::string declaredDefault(const std::string& name) const;

  const PipelineStep& step() const { return step_; }

 private:
  struct Definitions;
  PipelineStepBuilder& setRaw(const std::string& name, const std::string& value);
  std::unique_ptr<Definitions> defs_;
  PipelineStep step_;
};

}  // namespace hairdig
