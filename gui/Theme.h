// Theme: the dark, neutral look of DCC tools (Fusion style, grey-blue palette, orange accent for
// selection) so the viewport's colours read true and the UI recedes.
#pragma once

class QApplication;

namespace hairdig {

void applyDarkTheme(QApplication& app);

}  // namespace hairdig
