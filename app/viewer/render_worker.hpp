#pragma once
// A background thread for slow work (loading a light field, rendering a tab)
// so the UI never waits. Work is queued by slot: a newer task for a slot
// replaces the pending one, and cancels the running one of that slot, so the
// newest request always wins and abandoned work stops early. Cancellation
// reaches into lf::render through TBB: each task runs in its own
// task_group_context, which cancels every parallel loop it started.
#include <tbb/task_group.h>

#include <atomic>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace lfapp {

// What a task may ask while it runs: whether it was abandoned. The flag is
// for code that polls (lf::EstimateHooks::cancel); TBB loops stop by themselves.
class CancelToken {
 public:
  CancelToken(tbb::task_group_context& ctx, const std::atomic<bool>& flag)
      : ctx_(ctx), flag_(flag) {}
  bool cancelled() const { return flag_.load() || ctx_.is_group_execution_cancelled(); }
  const std::atomic<bool>* flag() const { return &flag_; }

 private:
  tbb::task_group_context& ctx_;
  const std::atomic<bool>& flag_;
};

class RenderWorker {
 public:
  using Task = std::function<void(const CancelToken&)>;
  // Called on the worker thread when a task ends in an exception it did not
  // catch (a task that was not cancelled): the slot and a one-line message.
  using OnError = std::function<void(int slot, const std::string& what)>;
  // `on_done` runs on the worker thread after each task (wake the UI there).
  explicit RenderWorker(std::function<void()> on_done = nullptr, OnError on_error = nullptr);
  ~RenderWorker();  // cancels what runs and joins
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  void submit(int slot, Task task);
  // Nothing pending and nothing running.
  bool idle() const;
  void wait_idle();
  // Waits at most `ms` milliseconds for idle; returns idle().
  bool wait_idle_for(int ms);

 private:
  void run();
  void cancel_running();  // with mutex_ held
  std::function<void()> on_done_;
  OnError on_error_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::map<int, Task> pending_;
  int running_slot_ = -1;
  tbb::task_group_context* running_ctx_ = nullptr;
  std::atomic<bool> running_cancelled_{false};
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace lfapp
