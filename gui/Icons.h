// Icons: the application's toolbar and panel icons, SVG line icons compiled in from
// resources/icons.qrc (resources/icons/<name>.svg). appIcon("cut") makes sure the resource is
// registered (the icons live in the static hairdig_gui library, whose resource initialiser the
// linker would otherwise drop) and returns the icon; an unknown name gives a null icon.
#pragma once

#include <QIcon>

namespace hairdig {

QIcon appIcon(const char* name);

}  // namespace hairdig
