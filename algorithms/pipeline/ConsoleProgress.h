// ConsoleProgress: the CLI's one-line progress bar on stderr ("[#####-----]  50%  stage").
// On a terminal it redraws in place at most every 100 ms; otherwise it prints one line per new
// stage. Ctrl+C (SIGINT) requests cancellation; the running algorithm stops at its next poll.
#pragma once

#include "model/Progress.h"

#include <chrono>
#include <string>

namespace hairdig {

class ConsoleProgress final : public Progress {
 public:
  explicit ConsoleProgress(bool quiet = false);
  ~ConsoleProgress() override;
  void report(double fraction, std::string_view stage) override;
  bool cancelled() const override;
  void finish();   // clears the bar line

 private:
  bool quiet_, tty_;
  bool drawn_ = false;
  std::string lastStage_;
  std::chrono::steady_clock::time_point lastDraw_{};
};

// Installs a SIGINT handler that marks every ConsoleProgress cancelled (a second Ctrl+C kills).
void installInterruptHandler();

}  // namespace hairdig
