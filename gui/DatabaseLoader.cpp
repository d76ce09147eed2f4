#include "gui/DatabaseLoader.h"

#include "algorithms/database/DefaultDatabase.h"
#include "algorithms/singleview/SingleViewPipeline.h"
#include "gui/JobRunner.h"
#include "gui/PhotoModeling.h"
#include "gui/WorkspaceHost.h"

#include <QFileInfo>

#include <filesystem>

namespace hairdig {

DatabaseLoader::DatabaseLoader(WorkspaceHost& host, std::shared_ptr<const HeadModel> standardHead,
                               std::function<void(const LoadedDatabase&)> onLoaded, std::function<void(const QString&, bool)> onFailed)
    : host_(host), head_(std::move(standardHead)), onLoaded_(std::move(onLoaded)), onFailed_(std::move(onFailed)) {}

bool DatabaseLoader::loadBuiltIn(bool quick) {
  auto db = std::make_shared<HairstyleDatabase>();
  auto built = std::make_shared<bool>(false);
  auto head = head_;
  running_ = true;
  const bool ok = host_.jobs()->start(
      quick ? "building the quick hairstyle database" : "loading the default hairstyle database",
      [db, built, head, quick](Progress& p) {
        if (quick) *db = buildQuickDatabase(*head, QuickDatabaseOptions{}, p);
        else *db = loadOrBuildDefaultDatabase(defaultDatabaseCacheDir(), p, built.get());
      },
      [this, db, built, quick] {
        running_ = false;
        LoadedDatabase l;
        l.database = db;
        l.name = quick ? QString("quick, %1 examples").arg(db->size())
                       : QString("default, %1 examples%2").arg(db->size()).arg(*built ? ", built and cached" : "");
        l.builtIn = !quick;
        onLoaded_(l);
      },
      [this](const QString& m) {
        running_ = false;
        onFailed_("hairstyle database not available: " + m, true);
      });
  if (!ok) running_ = false;
  return ok;
}

bool DatabaseLoader::open(const QString& path) {
  auto db = std::make_shared<HairstyleDatabase>();
  auto head = head_;
  const std::string file = path.toStdString();
  running_ = true;
  const bool ok = host_.jobs()->start(
      "opening the hairstyle database " + QFileInfo(path).fileName(),
      [db, head, file](Progress&) {
        *db = readHairstyleDatabase(file);
        checkDatabase(*db, *head, file);
      },
      [this, db, path, file] {
        running_ = false;
        LoadedDatabase l;
        l.database = db;
        l.name = QString("%1, %2 examples").arg(QFileInfo(path).fileName()).arg(db->size());
        l.file = std::filesystem::absolute(file).string();
        onLoaded_(l);
      },
      [this](const QString& m) {
        running_ = false;
        onFailed_("cannot use the hairstyle database: " + m, false);
      });
  if (!ok) running_ = false;
  return ok;
}

}  // namespace hairdig
