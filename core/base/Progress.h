#pragma once
// Progress and cancellation for long computations. Controllers in core/ take a
// ProgressSink& and a StopToken; the CLI passes a console sink, the GUI a sink that
// forwards through queued signals. Both are thread-safe to call from a worker.

#include <atomic>
#include <memory>
#include <string>

namespace hew {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  // fraction in [0, 1]; message is short ("detecting corners 3/8").
  virtual void report(double fraction, const std::string& message) = 0;
};

class NullProgress final : public ProgressSink {
 public:
  void report(double, const std::string&) override {}
};

// Maps [0, 1] of a step onto [from, to] of the whole: a job with several steps hands each
// step a sub-range of its own sink.
class ScaledProgress final : public ProgressSink {
 public:
  ScaledProgress(ProgressSink& parent, double from, double to)
      : parent_(parent), from_(from), to_(to) {}
  void report(double fraction, const std::string& message) override {
    parent_.report(from_ + (to_ - from_) * fraction, message);
  }

 private:
  ProgressSink& parent_;
  double from_, to_;
};

// Shared stop flag: the owner keeps a StopSource, workers poll StopToken::stopRequested().
class StopToken {
 public:
  StopToken() = default;
  explicit StopToken(std::shared_ptr<const std::atomic<bool>> flag) : flag_(std::move(flag)) {}
  bool stopRequested() const { return flag_ && flag_->load(std::memory_order_relaxed); }

 private:
  std::shared_ptr<const std::atomic<bool>> flag_;
};

class StopSource {
 public:
  StopSource() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  void requestStop() { flag_->store(true, std::memory_order_relaxed); }
  StopToken token() const { return StopToken(flag_); }

 private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

}  // namespace hew
