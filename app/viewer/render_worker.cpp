#include "viewer/render_worker.hpp"

namespace lfapp {

void RenderWorker::cancel_running() {
  running_cancelled_ = true;
  if (running_ctx_) running_ctx_->cancel_group_execution();
}

RenderWorker::RenderWorker(std::function<void()> on_done, OnError on_error)
    : on_done_(std::move(on_done)), on_error_(std::move(on_error)), thread_([this] { run(); }) {}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    pending_.clear();
    cancel_running();
  }
  wake_.notify_all();
  thread_.join();
}

void RenderWorker::submit(int slot, Task task) {
  {
    std::lock_guard lock(mutex_);
    pending_[slot] = std::move(task);
    if (running_slot_ == slot) cancel_running();
  }
  wake_.notify_all();
}

bool RenderWorker::idle() const {
  std::lock_guard lock(mutex_);
  return pending_.empty() && running_slot_ < 0;
}

void RenderWorker::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [&] { return pending_.empty() && running_slot_ < 0; });
}

bool RenderWorker::wait_idle_for(int ms) {
  std::unique_lock lock(mutex_);
  return idle_.wait_for(lock, std::chrono::milliseconds(ms),
                        [&] { return pending_.empty() && running_slot_ < 0; });
}

void RenderWorker::run() {
  for (;;) {
    Task task;
    int slot = -1;
    tbb::task_group_context ctx;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || !pending_.empty(); });
      if (stop_) return;
      auto it = pending_.begin();
      running_slot_ = slot = it->first;
      task = std::move(it->second);
      pending_.erase(it);
      running_ctx_ = &ctx;
      running_cancelled_ = false;
    }
    // Parallel loops started inside the group inherit ctx and stop when it is cancelled.
    tbb::task_group group(ctx);
    const CancelToken token(ctx, running_cancelled_);
    // A stray exception must neither end the worker nor vanish: it is reported,
    // so that the UI never waits for a result that will not come.
    std::string error;
    try {
      group.run_and_wait([&] { task(token); });
    } catch (const std::exception& e) {
      error = e.what();
    } catch (...) {
      error = "unknown exception";
    }
    if (!error.empty() && !token.cancelled() && on_error_) on_error_(slot, error);
    {
      std::lock_guard lock(mutex_);
      running_slot_ = -1;
      running_ctx_ = nullptr;
    }
    if (on_done_) on_done_();
    idle_.notify_all();
  }
}

}  // namespace lfapp
