// The GL function table the ImGui backend calls through, loaded without a GL
// context from a fake get-proc function. Debian's imgui 1.86 loader wrote one
// slot past its array here (docs/sanitizers.md): under UBSan this test aborted.
#include <doctest/doctest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "gl/gl_api.hpp"

namespace {

std::set<std::string> asked;
const char* missing_name = nullptr;
int reported_major = 3;

void any_function() {}
void get_integerv(GLenum pname, GLint* value) {
  *value = pname == GL_MAJOR_VERSION ? reported_major : 0;
}

lfgl::GlProc fake_get_proc(const char* name) {
  asked.insert(name);
  if (missing_name && std::string(name) == missing_name) return nullptr;
  if (std::string(name) == "glGetIntegerv") return reinterpret_cast<lfgl::GlProc>(&get_integerv);
  return &any_function;
}

}  // namespace

TEST_CASE("GL loader: fills every function the ImGui backend calls, by name, and the extras") {
  asked.clear();
  missing_name = nullptr;
  reported_major = 3;
  lfgl::load_gl(&fake_get_proc);
  // The header's 54; glTexSubImage2D, glFinish; the 9 of the offscreen target.
  CHECK(asked.size() == 54 + 2 + 9);
  CHECK(asked.count("glCheckFramebufferStatus") == 1);
  CHECK(asked.count("glViewport") == 1);
  CHECK(asked.count("glDrawElementsBaseVertex") == 1);
  CHECK(bool(imgl3wProcs.gl.Viewport));
  CHECK(reinterpret_cast<void*>(imgl3wProcs.gl.GetIntegerv) ==
        reinterpret_cast<void*>(&get_integerv));
  CHECK(bool(lfgl::extra.Finish));
  CHECK(bool(lfgl::extra.BindFramebuffer));
  CHECK(bool(lfgl::extra.TexSubImage2D));
}

TEST_CASE("GL loader: a missing function or an OpenGL below 3 is an error that names it") {
  missing_name = "glBindSampler";
  reported_major = 3;
  CHECK_THROWS_WITH_AS(lfgl::load_gl(&fake_get_proc), "OpenGL function glBindSampler is missing",
                       std::runtime_error);
  missing_name = nullptr;
  reported_major = 2;
  CHECK_THROWS_WITH_AS(lfgl::load_gl(&fake_get_proc), "OpenGL 3.3 is not available in this context",
                       std::runtime_error);
  reported_major = 3;
}
