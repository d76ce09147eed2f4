// RecentFiles: File > Open recent: the last kMaxRecentFiles files opened, imported or saved
// (absolute paths, newest first, kept in QSettings), each reopening its file; Clear list.
#pragma once

#include <QObject>
#include <QString>

#include <functional>

class QMenu;

namespace hairdig {

class RecentFiles : public QObject {
  Q_OBJECT

 public:
  // open: called with the path of the entry the user picks.
  RecentFiles(QMenu* menu, std::function<void(const QString&)> open, QObject* parent = nullptr);
  void add(const QString& path);

 private:
  void rebuild();

  QMenu* menu_;
  std::function<void(const QString&)> open_;
};

}  // namespace hairdig
