#include "gl/offscreen_target.hpp"

#include <string>

#include "gl/gl_api.hpp"
#include "gl/platform_error.hpp"

namespace lfgl {

OffscreenTarget::OffscreenTarget(int width, int height) {
  extra.GenFramebuffers(1, &framebuffer_);
  extra.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  extra.GenRenderbuffers(1, &colour_);
  extra.BindRenderbuffer(GL_RENDERBUFFER, colour_);
  extra.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  extra.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  if (extra.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    release();
    throw PlatformError("the " + std::to_string(width) + "x" + std::to_string(height) +
                        " RGBA8 framebuffer object is incomplete");
  }
}

OffscreenTarget::~OffscreenTarget() {
  release();
}

void OffscreenTarget::release() {
  extra.BindFramebuffer(GL_FRAMEBUFFER, 0);
  extra.DeleteRenderbuffers(1, &colour_);
  extra.DeleteFramebuffers(1, &framebuffer_);
}

}  // namespace lfgl
