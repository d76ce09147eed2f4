// Starts the Qt application and the main window; returns the exit code of the event loop.
#pragma once

namespace hairdig {

int runGui(int argc, char** argv);

}  // namespace hairdig
