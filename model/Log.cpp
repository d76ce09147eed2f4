#include "model/Log.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace hairdig {
namespace {
std::mutex g_mutex;
LogSink g_sink;
std::atomic<int> g_level{static_cast<int>(LogLevel::Info)};
const char* levelName(LogLevel l) {
  switch (l) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
  }
  return "?";
}
}  // namespace

void setLogSink(LogSink sink) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_sink = std::move(sink);
}
void setLogLevel(LogLevel minimum) { g_level.store(static_cast<int>(minimum)); }
LogLevel logLevel() { return static_cast<LogLevel>(g_level.load()); }

void logMessage(LogLevel level, std::string_view message) {
  if (level < logLevel()) return;
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_sink) {
    g_sink(level, message);
  } else {
    std::fprintf(stderr, "hairdig [%s] %.*s\n", levelName(level), static_cast<int>(message.size()),
                 message.data());
  }
}

}  // namespace hairdig
