// `hairdig simulate-db [--cache DIR] [--export DIR]`: the 18 Super-Helices example databases of
// chapter 3.3 (kappa1^0 in 0.01..0.06, k in {1, 1.5, 2}), loaded from the disk cache when it holds
// them for the same parameters, simulated (and cached) otherwise. --curvature-max 0.12 (beyond the
// thesis) also makes the databases of kappa1^0 0.07..0.12 that `capture --db-set extended` uses.
#include "algorithms/pipeline/CommandTable.h"

#include "algorithms/capture/ExampleDatabase.h"
#include "io/StrandIO.h"
#include "model/Error.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace hairdig {
namespace {

struct SimulateDbArgs {
  std::string cache = defaultExampleCacheDir();
  std::string exportDir;
  ExampleDatabaseOptions options;
  double curvatureMax = 0.06;
};

void runSimulateDb(const SimulateDbArgs& a, CommandContext& ctx) {
  std::error_code ec;
  std::filesystem::create_directories(a.cache, ec);
  if (ec) throw InputError(a.cache + ": cannot create the cache folder (" + ec.message() + ")");
  ExampleCacheStats stats;
  std::vector<ExampleDatabase> dbs;
  {
    RunReport::Stage s(ctx.report, "example databases");
    dbs = loadOrSimulateExampleDatabases(a.cache, databaseParametersUpTo(a.curvatureMax), a.options, ctx.progress, &stats);
    std::size_t strands = 0;
    for (const auto& db : dbs) strands += db.strands.strandCount();
    s.set("databases", dbs.size()).set("strands", strands).set("loaded", stats.loaded)
        .set("simulated", stats.simulated).set("rejected", stats.rejected);
  }
  if (!a.exportDir.empty()) {
    RunReport::Stage s(ctx.report, "export");
    std::filesystem::create_directories(a.exportDir, ec);
    if (ec) throw InputError(a.exportDir + ": cannot create the export folder (" + ec.message() + ")");
    for (const auto& db : dbs) {
      std::filesystem::path p = std::filesystem::path(a.exportDir) / exampleDatabaseFileName(db.params);
      p.replace_extension(".hair");
      saveHairstyle(p.string(), db.strands);
    }
  }
  std::printf("%zu example databases in %s: %d loaded from the cache, %d simulated%s\n", dbs.size(), a.cache.c_str(),
              stats.loaded, stats.simulated,
              stats.rejected ? (", " + std::to_string(stats.rejected) + " stale or damaged files rebuilt").c_str() : "");
}

}  // namespace

void addSimulateDbCommand(std::vector<CommandDef>& table) {
  table.push_back({"simulate-db", "chapter 3.3: simulate (or load cached) the 18 Super-Helices example databases",
                   [](CLI::App& sub) -> CommandRunner {
                     auto a = std::make_shared<SimulateDbArgs>();
                     sub.add_option("--cache", a->cache, "cache folder")->capture_default_str();
                     sub.add_option("--export", a->exportDir, "also write every database as .hair into this folder");
                     sub.add_option("--curvature-max", a->curvatureMax,
                                    "largest kappa1^0 (1/mm, 0.01 steps, 3 stiffnesses each): 0.06 = the thesis' 18; "
                                    "0.12 = extended set of 36 (beyond the thesis, tight curls)")
                         ->check(CLI::Range(0.01, 0.2))->capture_default_str();
                     sub.add_option("--phi-samples", a->options.phiSamples, "root directions per database (even)")
                         ->check(CLI::Range(2, 360))->capture_default_str();
                     sub.add_option("--length-samples", a->options.lengthSamples, "strand lengths in 100-400 mm")
                         ->check(CLI::Range(1, 301))->capture_default_str();
                     return [a](CommandContext& ctx) {
                       if (a->options.phiSamples % 2 != 0)
                         throw InputError("--phi-samples must be even (the mirror symmetry pairs the directions)");
                       runSimulateDb(*a, ctx);
                     };
                   }});
}

}  // namespace hairdig
