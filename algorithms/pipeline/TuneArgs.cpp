#include "algorithms/pipeline/TuneArgs.h"

#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>

namespace hairdig {

OptionRegistry tuneRegistry(const TuneArgs& args) {
  OptionRegistry r("--tune");
  r.setListHint("'hairdig " + args.command + " --tune-list'");
  return r;
}

void applyTunes(const TuneArgs& args, OptionRegistry& r) { r.applyAll(args.items); }

void addTuneOptions(CLI::App& sub, TuneArgs& args, TuneRegistryFactory defaults) {
  args.command = sub.get_name();
  auto factory = std::make_shared<TuneRegistryFactory>(std::move(defaults));
  const std::string command = args.command;
  // Checked against the default registry at parse time (keys, types and ranges do not depend on
  // the values the command's flags set). CLI11 prefixes the message with "--tune: " itself.
  const CLI::Validator check(
      [factory, command](std::string& item) {
        std::string error;
        (*factory)([&](OptionRegistry& defaults) {
          defaults.setListHint("'hairdig " + command + " --tune-list'");
          try {
            defaults.check(item);
          } catch (const InputError& e) {
            error = e.what();
          }
        });
        const std::string prefix = "--tune: ";
        if (error.compare(0, prefix.size(), prefix) == 0) error.erase(0, prefix.size());
        return error;
      },
      "");   // no validator name: --help shows just KEY=VALUE
  sub.add_option("--tune", args.items,
                 "set one option of the pipeline (repeatable; applied after the other flags; keys: --tune-list)")
      ->check(check)
      ->type_name("KEY=VALUE");
  sub.add_flag_function(
      "--tune-list",
      [factory, command](std::int64_t) {
        (*factory)([&](OptionRegistry& r) {
          std::printf("hairdig %s: %zu options for --tune KEY=VALUE (defaults before the command's own flags)\n%s",
                      command.c_str(), r.size(), r.list().c_str());
        });
        throw CLI::Success();
      },
      "print every --tune key with its type, default, range and help, and exit");
}

}  // namespace hairdig
