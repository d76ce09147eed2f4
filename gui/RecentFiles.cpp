#include "gui/RecentFiles.h"

#include <QAction>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <QStringList>

namespace hairdig {

namespace {

constexpr int kMaxRecentFiles = 8;
const char* kRecentKey = "recentFiles";

}  // namespace

RecentFiles::RecentFiles(QMenu* menu, std::function<void(const QString&)> open, QObject* parent)
    : QObject(parent), menu_(menu), open_(std::move(open)) {
  rebuild();
}

void RecentFiles::add(const QString& path) {
  QSettings s;
  QStringList files = s.value(kRecentKey).toStringList();
  const QString abs = QFileInfo(path).absoluteFilePath();
  files.removeAll(abs);
  files.prepend(abs);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  s.setValue(kRecentKey, files);
  rebuild();
}

void RecentFiles::rebuild() {
  if (!menu_) return;
  menu_->clear();
  const QStringList files = QSettings().value(kRecentKey).toStringList();
  for (const QString& f : files) {
    QAction* a = menu_->addAction(QFileInfo(f).fileName(), this, [this, f] { open_(f); });
    a->setToolTip(f);
    a->setStatusTip(f);
  }
  if (files.isEmpty()) menu_->addAction("(no recent files)")->setEnabled(false);
  else {
    menu_->addSeparator();
    menu_->addAction("Clear list", this, [this] {
      QSettings().remove(kRecentKey);
      rebuild();
    });
  }
}

}  // namespace hairdig
