#include "gui/Icons.h"

#include <QFile>
#include <QString>

// Q_INIT_RESOURCE must be called outside any namespace.
static void registerIconResources() { Q_INIT_RESOURCE(icons); }

namespace hairdig {

QIcon appIcon(const char* name) {
  static const bool registered = [] {
    registerIconResources();
    return true;
  }();
  (void)registered;
  const QString path = QString(":/icons/%1.svg").arg(QString::fromLatin1(name));
  return QFile::exists(path) ? QIcon(path) : QIcon();
}

}  // namespace hairdig
