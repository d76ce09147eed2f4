#include "algorithms/pipeline/HeadArgs.h"

#include "algorithms/synth/DefaultHead.h"
#include "io/HeadIO.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

namespace hairdig {

void addHeadOptions(CLI::App& sub, HeadArgs& args) {
  sub.add_option("--head", args.mesh, "head mesh (.obj .ply .off .stl; mm, y up) instead of the default head")
      ->check(CLI::ExistingFile)
      ->type_name("MESH");
  sub.add_option("--scalp", args.scalp, "scalp mask of --head: vertex list (.txt/.json) or texture (.png)")
      ->check(CLI::ExistingFile)
      ->type_name("MASK");
}

std::shared_ptr<const HeadModel> resolveHead(const HeadArgs& args) {
  if (args.mesh.empty()) {
    if (!args.scalp.empty()) throw InputError(args.scalp + ": --scalp given without --head");
    return std::shared_ptr<const HeadModel>(&defaultHead(), [](const HeadModel*) {});
  }
  if (args.scalp.empty()) throw InputError(args.mesh + ": a user head needs --scalp (vertex list or texture)");
  return std::make_shared<HeadModel>(readHeadModel(args.mesh, args.scalp));
}

}  // namespace hairdig
