#pragma once
// The framebuffer a headless session draws into and reads back: a framebuffer
// object with one RGBA8 colour renderbuffer, bound while it lives. EGL's
// surfaceless context has no default framebuffer, and OSMesa draws into the
// same kind of target so that the two back ends rasterise identically (Mesa
// flips window-system buffers, not framebuffer objects; docs/headless-backends.md).
namespace lfgl {

class OffscreenTarget {
 public:
  // Needs load_gl() done. Throws PlatformError if the framebuffer is incomplete.
  OffscreenTarget(int width, int height);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

 private:
  void release();
  unsigned framebuffer_ = 0, colour_ = 0;
};

}  // namespace lfgl
