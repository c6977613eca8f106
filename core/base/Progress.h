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
