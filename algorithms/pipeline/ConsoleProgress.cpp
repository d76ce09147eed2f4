#include "algorithms/pipeline/ConsoleProgress.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <mutex>
#include <unistd.h>

namespace hairdig {
namespace {
std::atomic<int> g_interrupts{0};
std::mutex g_drawMutex;

extern "C" void onInterrupt(int) {
  if (g_interrupts.fetch_add(1) >= 1) {
    std::signal(SIGINT, SIG_DFL);
    std::raise(SIGINT);
  }
}
}  // namespace

void installInterruptHandler() { std::signal(SIGINT, onInterrupt); }

ConsoleProgress::ConsoleProgress(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0) {}

ConsoleProgress::~ConsoleProgress() { finish(); }

bool ConsoleProgress::cancelled() const { return g_interrupts.load() > 0; }

void ConsoleProgress::report(double fraction, std::string_view stage) {
  if (quiet_) return;
  std::lock_guard<std::mutex> lock(g_drawMutex);
  const bool newStage = stage != lastStage_;
  if (!tty_) {
    if (newStage && !stage.empty()) std::fprintf(stderr, "hairdig: %.*s\n", int(stage.size()), stage.data());
    lastStage_ = std::string(stage);
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (!newStage && now - lastDraw_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
  lastDraw_ = now;
  lastStage_ = std::string(stage);
  const double f = fraction < 0 ? 0 : (fraction > 1 ? 1 : fraction);
  constexpr int kWidth = 30;
  const int filled = int(f * kWidth + 0.5);
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '-';
  bar[kWidth] = 0;
  std::string text(stage.substr(0, 60));
  std::fprintf(stderr, "\r[%s] %3d%%  %-60s", bar, int(f * 100 + 0.5), text.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ConsoleProgress::finish() {
  std::lock_guard<std::mutex> lock(g_drawMutex);
  if (drawn_ && tty_) {
    std::fprintf(stderr, "\r%100s\r", "");
    std::fflush(stderr);
  }
  drawn_ = false;
}

}  // namespace hairdig
