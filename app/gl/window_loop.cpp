#include "gl/window_loop.hpp"

namespace lfgl {

long run_window_loop(GlfwWindow& window, ImGuiDriver& driver,
                     const std::function<FrameRequest()>& ui, const WindowLoopOptions& o) {
  long frames = 0;
  int frames_left = o.frames_after_event;
  double wake_after = -1;
  while (!window.should_close()) {
    if (frames_left > 0) {
      window.poll_events();
    } else {
      window.wait_events(wake_after);  // wake_after < 0: no timeout
      frames_left = o.frames_after_event;
    }
    driver.begin_frame();
    const FrameRequest r = ui();
    driver.end_frame(o.clear_rgb[0], o.clear_rgb[1], o.clear_rgb[2]);
    window.swap_buffers();
    if (o.after_present) o.after_present();
    ++frames;
    --frames_left;
    wake_after = r.wake_after_s;
    if (r.close) break;
  }
  return frames;
}

}  // namespace lfgl
