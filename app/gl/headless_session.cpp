#include "gl/headless_session.hpp"

#include "gl/gl_api.hpp"
#include "gl/gl_texture.hpp"

namespace lfgl {

HeadlessSession::HeadlessSession(HeadlessBackend backend, int width, int height, float frame_time_s)
    : context_(make_headless_context(backend, width, height)) {
  load_gl(context_->get_proc());
  target_ = std::make_unique<OffscreenTarget>(width, height);
  driver_ = std::make_unique<ImGuiDriver>(width, height, frame_time_s);
}

void HeadlessSession::frame(const std::function<void()>& ui, const HeadlessInput& input) {
  driver_->begin_frame(input);
  ui();
  driver_->end_frame();
}

lf::Image HeadlessSession::settle(const std::function<void()>& ui, const HeadlessInput& input,
                                  const std::function<bool()>& ready, const SettleOptions& o,
                                  int* frames) {
  uint64_t previous = 0;
  int n = 0;
  for (;;) {
    frame(ui, input);
    ++n;
    const uint64_t h = driver_->draw_hash();
    const bool stable = n >= o.min_frames && h == previous && (!ready || ready());
    previous = h;
    if (stable || n >= o.max_frames) break;
  }
  extra.Finish();
  if (frames) *frames = n;
  return read_framebuffer(width(), height());
}

}  // namespace lfgl
