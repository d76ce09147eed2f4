// The head options several commands share: --head MESH with --scalp MASK replaces the built-in
// default head. addHeadOptions declares them, resolveHead loads the head after parsing.
#pragma once

#include "model/HeadModel.h"

#include <memory>
#include <string>

namespace CLI {
class App;
}

namespace hairdig {

struct HeadArgs {
  std::string mesh;    // empty = the default head
  std::string scalp;   // vertex list (.txt/.json) or texture (.png)
  bool given() const { return !mesh.empty(); }
};
void addHeadOptions(CLI::App& sub, HeadArgs& args);
// The user head when --head is given (it needs --scalp), else the built-in default head.
std::shared_ptr<const HeadModel> resolveHead(const HeadArgs& args);

}  // namespace hairdig
