// `--tune KEY=VALUE` (repeatable) and `--tune-list`, the same on every command that runs Options
// (capture, single-view, braid, volume, regrow, polystrips), generated from the chapter's option
// registry (algorithms/common/OptionRegistry.h). A command declares them with
//     addTuneOptions(sub, a->tune, registerCaptureOptions);
// and, where its Options are filled from its own flags (before the pipeline runs), applies them with
//     applyTunes(a.tune, registerCaptureOptions, opt);
// so the flags (--strands, --seed, ...) come first and the tunes override them. Each --tune is
// checked while the command line is parsed (a wrong key or value exits 2 before any input is
// read); --tune-list prints the registry's table (key, type, default, range, help; the defaults
// are the Options' own, before the command's flags) and exits 0 without the required options.
#pragma once

#include "algorithms/common/OptionRegistry.h"

#include <functional>
#include <string>
#include <tuple>
#include <vector>

namespace CLI {
class App;
}

namespace hairdig {

struct TuneArgs {
  std::vector<std::string> items;   // KEY=VALUE, in command-line order
  std::string command;              // the subcommand's name, for messages
};

// A registry bound to default-constructed Options, built on demand (for checks and the list).
using TuneRegistryFactory = std::function<void(const std::function<void(OptionRegistry&)>& use)>;

void addTuneOptions(CLI::App& sub, TuneArgs& args, TuneRegistryFactory defaults);
// Applies args.items through `r` in order (InputError on a bad key or value).
void applyTunes(const TuneArgs& args, OptionRegistry& r);
// The registry context of a command's tunes: "--tune", listing hint "hairdig <command> --tune-list".
OptionRegistry tuneRegistry(const TuneArgs& args);

template <class... Options>
void addTuneOptions(CLI::App& sub, TuneArgs& args, void (*registerOptions)(OptionRegistry&, Options&...)) {
  addTuneOptions(sub, args, [registerOptions](const std::function<void(OptionRegistry&)>& use) {
    std::tuple<Options...> defaults;
    OptionRegistry r;
    std::apply([&](auto&... o) { registerOptions(r, o...); }, defaults);
    use(r);
  });
}

template <class... Options>
void applyTunes(const TuneArgs& args, void (*registerOptions)(OptionRegistry&, Options&...), Options&... options) {
  if (args.items.empty()) return;
  OptionRegistry r = tuneRegistry(args);
  registerOptions(r, options...);
  applyTunes(args, r);
}

}  // namespace hairdig
