// Minimal leveled logging for the Qt-free core. The sink is replaceable (the GUI routes it to
// its log panel, the CLI to stderr); the default sink writes "hairdig [level] message" to stderr.
#pragma once

#include <functional>
#include <sstream>
#include <string>
#include <string_view>

namespace hairdig {

enum class LogLevel { Debug = 0, Info = 1, Warning = 2, Error = 3 };

using LogSink = std::function<void(LogLevel, std::string_view)>;

void setLogSink(LogSink sink);           // empty sink restores the default (stderr)
void setLogLevel(LogLevel minimum);      // messages below are dropped
LogLevel logLevel();
void logMessage(LogLevel level, std::string_view message);

template <typename... Args>
void logf(LogLevel level, const Args&... args) {
  if (level < logLevel()) return;
  std::ostringstream os;
  (os << ... << args);
  logMessage(level, os.str());
}
template <typename... Args> void logInfo(const Args&... a) { logf(LogLevel::Info, a...); }
template <typename... Args> void logWarning(const Args&... a) { logf(LogLevel::Warning, a...); }
template <typename... Args> void logDebug(const Args&... a) { logf(LogLevel::Debug, a...); }
template <typename... Args> void logError(const Args&... a) { logf(LogLevel::Error, a...); }

}  // namespace hairdig
