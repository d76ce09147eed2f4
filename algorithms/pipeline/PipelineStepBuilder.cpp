#include "algorithms/pipeline/PipelineStepBuilder.h"

#include "algorithms/pipeline/CommandTable.h"

#include <CLI/CLI.hpp>

#include <stdexcept>

namespace hairdig {

namespace {
// Whether an option takes a value: a flag expects no items (CLI11 keeps a flag's type size at 1
// and its expected count at 0).
bool takesValue(const CLI::Option& o) { return o.get_items_expected_max() != 0; }
}  // namespace

// The command's CLI11 definitions, declared exactly as the command line declares them.
struct PipelineStepBuilder::Definitions {
  CLI::App app;
  CLI::App* command = nullptr;
  std::string label;

  const CLI::Option& option(const std::string& name) const {
    const CLI::Option* o = command->get_option_no_throw("--" + name);
    if (!o) throw std::invalid_argument("pipeline step '" + label + "': the command has no option --" + name);
    return *o;
  }
};

PipelineStepBuilder::PipelineStepBuilder(const std::string& command, const std::string& subcommand)
    : defs_(std::make_unique<Definitions>()) {
  const CommandDef* def = nullptr;
  for (const CommandDef& d : commandTable())
    if (d.name == command) def = &d;
  if (!def) throw std::invalid_argument("pipeline step: no command '" + command + "'");
  CLI::App* sub = defs_->app.add_subcommand(def->name, def->summary);
  def->configure(*sub);
  defs_->label = command;
  defs_->command = sub;
  step_.command = command;
  if (!subcommand.empty()) {
    CLI::App* s = nullptr;
    for (CLI::App* c : sub->get_subcommands([](CLI::App*) { return true; }))
      if (c->get_name() == subcommand) s = c;
    if (!s) throw std::invalid_argument("pipeline step: '" + command + "' has no subcommand '" + subcommand + "'");
    defs_->command = s;
    defs_->label = command + " " + subcommand;
    step_.args.push_back(subcommand);
  }
}

PipelineStepBuilder::~PipelineStepBuilder() = default;

PipelineStepBuilder& PipelineStepBuilder::setRaw(const std::string& name, const std::string& value) {
  const CLI::Option& o = defs_->option(name);
  if (!takesValue(o))
    throw std::invalid_argument("pipeline step '" + defs_->label + "': --" + name + " is a flag and takes no value");
  step_.args.push_back("--" + name);
  step_.args.push_back(value);
  return *this;
}

PipelineStepBuilder& PipelineStepBuilder::set(const std::string& name, const std::string& value) { return setRaw(name, value); }

PipelineStepBuilder& PipelineStepBuilder::set(const std::string& name, double value) {
  return setRaw(name, pipelineArgument(value));
}

PipelineStepBuilder& PipelineStepBuilder::flag(const std::string& name, bool on) {
  const CLI::Option& o = defs_->option(name);
  if (takesValue(o))
    throw std::invalid_argument("pipeline step '" + defs_->label + "': --" + name + " takes a value; use set()");
  if (on) step_.args.push_back("--" + name);
  return *this;
}

std::string PipelineStepBuilder::declaredDefault(const std::string& name) const { return defs_->option(name).get_default_str(); }

}  // namespace hairdig
