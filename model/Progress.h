// Progress reporting and cooperative cancellation for long work.
// Every long operation takes a Progress&: it reports a fraction in [0,1] with a stage text and
// polls cancelled(). The GUI shows it as a progress bar with Cancel, the CLI as a one-line bar.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hairdig {

// Thrown by Progress::checkCancelled() when the user asked to stop; callers leave state unchanged.
class CancelledError : public std::runtime_error {
 public:
  CancelledError() : std::runtime_error("cancelled by the user") {}
};

class Progress {
 public:
  virtual ~Progress() = default;
  // fraction in [0,1] of the whole job; stage names what is running ("growing cover strands").
  virtual void report(double fraction, std::string_view stage) = 0;
  virtual bool cancelled() const = 0;
  void checkCancelled() const {
    if (cancelled()) throw CancelledError();
  }
};

// Discards reports, never cancels.
class NullProgress final : public Progress {
 public:
  void report(double, std::string_view) override {}
  bool cancelled() const override { return false; }
};

// Maps [0,1] of a sub-task onto [begin,end] of a parent, prefixing the stage text.
class SubProgress final : public Progress {
 public:
  SubProgress(Progress& parent, double begin, double end, std::string prefix = {})
      : parent_(parent), begin_(begin), end_(end), prefix_(std::move(prefix)) {}
  void report(double fraction, std::string_view stage) override {
    std::string text = prefix_.empty() ? std::string(stage)
                                       : (stage.empty() ? prefix_ : prefix_ + ": " + std::string(stage));
    parent_.report(begin_ + (end_ - begin_) * clamp01(fraction), text);
  }
  bool cancelled() const override { return parent_.cancelled(); }

 private:
  static double clamp01(double f) { return f < 0 ? 0 : (f > 1 ? 1 : f); }
  Progress& parent_;
  double begin_, end_;
  std::string prefix_;
};

// Thread-safe progress with a callback and an atomic cancel flag (GUI workers, CLI bar).
class CallbackProgress final : public Progress {
 public:
  using Callback = std::function<void(double, const std::string&)>;
  explicit CallbackProgress(Callback cb = {}) : cb_(std::move(cb)) {}
  void report(double fraction, std::string_view stage) override {
    std::lock_guard<std::mutex> lock(mutex_);
    fraction_ = fraction;
    stage_ = std::string(stage);
    if (cb_) cb_(fraction_, stage_);
  }
  bool cancelled() const override { return cancel_.load(std::memory_order_relaxed); }
  void requestCancel() { cancel_.store(true, std::memory_order_relaxed); }
  double fraction() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return fraction_;
  }
  std::string stage() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return stage_;
  }

 private:
  Callback cb_;
  mutable std::mutex mutex_;
  double fraction_ = 0;
  std::string stage_;
  std::atomic<bool> cancel_{false};
};

}  // namespace hairdig
