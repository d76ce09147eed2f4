// DatabaseLoader: the photo workflow's hairstyle database (chapter 5.2), made ready on a
// background job: the quick one (built in seconds from five presets and their mirrors), the
// built-in default one (loaded from ~/.cache/hairdig/hairstyles, built and cached on first use),
// or a .hdb file written by `hairdig database --from DIR`, checked against the standard head.
#pragma once

#include "algorithms/singleview/HairstyleDatabase.h"
#include "model/HeadModel.h"

#include <QString>

#include <functional>
#include <memory>
#include <string>

namespace hairdig {

class WorkspaceHost;

struct LoadedDatabase {
  std::shared_ptr<const HairstyleDatabase> database;
  QString name;          // for the panel: "quick, 10 examples", "default, 140 examples", "db.hdb, ..."
  bool builtIn = false;  // the default database, which `hairdig single-view` loads by itself
  std::string file;      // the absolute path of an opened .hdb, else empty
};

class DatabaseLoader {
 public:
  // onLoaded runs on the GUI thread when a database is ready, onFailed with the reason (the job's
  // message, also "cancelled") and whether it was loadBuiltIn (true) or open (false).
  DatabaseLoader(WorkspaceHost& host, std::shared_ptr<const HeadModel> standardHead,
                 std::function<void(const LoadedDatabase&)> onLoaded, std::function<void(const QString&, bool)> onFailed);

  // False when the job could not start (another one runs).
  bool loadBuiltIn(bool quick);
  bool open(const QString& path);
  bool isRunning() const { return running_; }

 private:
  WorkspaceHost& host_;
  std::shared_ptr<const HeadModel> head_;
  std::function<void(const LoadedDatabase&)> onLoaded_;
  std::function<void(const QString&, bool)> onFailed_;
  bool running_ = false;
};

}  // namespace hairdig
