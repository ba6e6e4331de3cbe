#pragma once
// A headless UI session: a headless GL context (EGL or OSMesa, chosen by name:
// gl/headless_context.hpp), the GL functions and an ImGui driver in headless
// mode, ready for frames. settle() renders frames until the
// app says its data is ready and the layout stops changing, then reads the
// picture back: what `lfview shot` (and any headless screenshot) needs.
#include <functional>
#include <memory>

#include "gl/headless_context.hpp"
#include "gl/imgui_driver.hpp"
#include "gl/offscreen_target.hpp"
#include "lfview/image/image.hpp"

namespace lfgl {

struct SettleOptions {
  int min_frames = 3;   // ImGui needs a couple of frames to size auto windows
  int max_frames = 60;  // give up waiting for a stable layout after this many
};

class HeadlessSession {
 public:
  // Throws PlatformError when the back end cannot provide GL 3.3.
  HeadlessSession(HeadlessBackend backend, int width, int height, float frame_time_s = 1.f / 60);

  int width() const { return context_->width(); }
  int height() const { return context_->height(); }
  // The back end in use (never Auto).
  HeadlessBackend backend() const { return context_->backend(); }
  ImGuiDriver& driver() { return *driver_; }

  // One frame: begin, ui(), end.
  void frame(const std::function<void()>& ui, const HeadlessInput& input = {});
  // Frames with the same input until ready() holds and two successive frames
  // draw the same; returns the last frame (top-down RGB). Returns how many
  // frames it took in *frames when given.
  lf::Image settle(const std::function<void()>& ui, const HeadlessInput& input = {},
                   const std::function<bool()>& ready = nullptr, const SettleOptions& options = {},
                   int* frames = nullptr);

 private:
  std::unique_ptr<HeadlessContext> context_;
  std::unique_ptr<OffscreenTarget> target_;
  std::unique_ptr<ImGuiDriver> driver_;  // destroyed first, then the target, then the context
};

}  // namespace lfgl
