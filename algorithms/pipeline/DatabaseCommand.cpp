// `hairdig database --from DIR --out db.hdb [--units --up]` | `hairdig database --default [--cache DIR]
// [--out db.hdb]`: the hairstyle database of chapter 5.2 (algorithms/singleview/HairstyleDatabase).
#include "algorithms/pipeline/CommandTable.h"
#include "algorithms/pipeline/ImportArgs.h"

#include "algorithms/database/DatabaseRecipe.h"
#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/scene/DefaultHead.h"
#include "io/AtomicFile.h"
#include "io/StrandIO.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

namespace hairdig {
namespace {

struct DatabaseArgs {
  std::string from, recipe, out, cache = defaultDatabaseCacheDir(), exportDir;
  bool useDefault = false, noMirror = false;
  ImportArgs import;
  HairstyleDatabaseOptions options;
};

void runDatabase(const DatabaseArgs& a, CommandContext& ctx) {
  if (int(a.useDefault) + int(!a.from.empty()) + int(!a.recipe.empty()) != 1)
    throw InputError("database: give exactly one of --from DIR, --recipe FILE and --default");
  if (!a.from.empty() && a.out.empty()) throw InputError("database: --from needs --out db.hdb");
  if (!a.recipe.empty() && a.out.empty()) throw InputError("database: --recipe needs --out db.hdb");
  HairstyleDatabase db;
  bool built = true;
  {
    RunReport::Stage s(ctx.report, a.useDefault ? "default database" : "build database");
    if (a.useDefault) {
      db = loadOrBuildDefaultDatabase(a.cache, ctx.progress, &built);
    } else if (!a.recipe.empty()) {
      db = buildDatabaseFromRecipe(parseDatabaseRecipe(readWholeFile(a.recipe), a.recipe), defaultHead(), ctx.progress);
    } else {
      db = buildDatabaseFromFolder(a.from, resolveImport(a.import), defaultHead(), a.options, ctx.progress);
    }
    std::size_t strands = 0;
    for (const auto& e : db.examples) strands += e.strands.strandCount();
    s.set("examples", db.size()).set("strands", strands).set("built", built);
  }
  if (!a.out.empty()) {
    RunReport::Stage s(ctx.report, "write");
    writeHairstyleDatabase(a.out, db);
  }
  if (!a.exportDir.empty()) {
    RunReport::Stage s(ctx.report, "export");
    std::error_code ec;
    std::filesystem::create_directories(a.exportDir, ec);
    if (ec) throw InputError(a.exportDir + ": cannot create the export folder (" + ec.message() + ")");
    for (std::size_t i = 0; i < db.size(); ++i) {
      std::string name = db.examples[i].name;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
      saveHairstyle((std::filesystem::path(a.exportDir) / (std::to_string(i) + "_" + name + ".hair")).string(),
                    db.examples[i].strands);
    }
  }
  std::printf("%zu examples (%s)%s%s\n", db.size(),
              a.useDefault ? (built ? "default database, built and cached" : "default database, from the cache")
                           : (a.recipe.empty() ? "built from the folder" : "built from the recipe"),
              a.out.empty() ? "" : ", written to ", a.out.c_str());
}

}  // namespace

void addDatabaseCommand(std::vector<CommandDef>& table) {
  table.push_back({"database", "chapter 5.2: build a hairstyle database from a folder of strand files, or the default one",
                   [](CLI::App& sub) -> CommandRunner {
                     auto a = std::make_shared<DatabaseArgs>();
                     sub.add_option("--from", a->from, "folder of strand files aligned to the standard head")
                         ->check(CLI::ExistingDirectory);
                     sub.add_option("--recipe", a->recipe,
                                    "a database recipe (.json, as resources/database/default.json; e.g. "
                                    "resources/database/portraits.json)")
                         ->check(CLI::ExistingFile);
                     sub.add_flag("--default", a->useDefault,
                                  "the built-in database of synthetic styles (built on first use and cached)");
                     sub.add_option("--out", a->out, "output database (.hdb)");
                     sub.add_option("--cache", a->cache, "cache folder of the default database")->capture_default_str();
                     sub.add_option("--export", a->exportDir, "also write every example's stored strands as .hair");
                     sub.add_option("--regrow", a->options.regrowStrands, "strands regrown per example")
                         ->check(CLI::Range(1, 200000))->capture_default_str();
                     sub.add_option("--stored", a->options.storedStrands, "regrown strands kept per example")
                         ->check(CLI::Range(1, 200000))->capture_default_str();
                     sub.add_option("--voxel", a->options.fieldVoxelMm, "orientation field cell (mm)")
                         ->check(CLI::Range(1.0, 50.0))->capture_default_str();
                     sub.add_flag("--no-mirror", a->noMirror, "do not add mirrored copies");
                     addImportOptions(sub, a->import);
                     return [a](CommandContext& ctx) {
                       a->options.mirror = !a->noMirror;
                       runDatabase(*a, ctx);
                     };
                   }});
}

}  // namespace hairdig
