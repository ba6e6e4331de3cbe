// The one key-name table (gl/key_names.hpp) that the viewer's and the kiosk's
// scripts both read: one spelling per key, any case, the same modifiers.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <doctest/doctest.h>

#include <string>

#include "gl/key_names.hpp"
#include "lfview/util/error.hpp"
#include "vote/vote_script.hpp"

namespace {

int key_of(const char* name) {
  const auto chord = lfgl::parse_key_chord(name);
  return chord ? chord->key : -1;
}

}  // namespace

TEST_CASE("key names: one table, case-insensitive, for the viewer's and the kiosk's spellings") {
  // The kiosk wrote "Escape", the viewer "escape": one key now.
  CHECK(key_of("Escape") == GLFW_KEY_ESCAPE);
  CHECK(key_of("escape") == GLFW_KEY_ESCAPE);
  CHECK(key_of("Enter") == GLFW_KEY_ENTER);
  CHECK(key_of("KPEnter") == GLFW_KEY_KP_ENTER);
  CHECK(key_of("left") == GLFW_KEY_LEFT);
  CHECK(key_of("plus") == GLFW_KEY_EQUAL);
  CHECK(key_of("Minus") == GLFW_KEY_MINUS);
  CHECK(key_of("[") == GLFW_KEY_LEFT_BRACKET);
  CHECK(key_of("]") == GLFW_KEY_RIGHT_BRACKET);
  CHECK(key_of("f") == GLFW_KEY_F);
  CHECK(key_of("G") == GLFW_KEY_G);
  CHECK(key_of("7") == GLFW_KEY_7);
  CHECK(key_of("F1") == GLFW_KEY_F1);
  CHECK(key_of("f11") == GLFW_KEY_F11);
  CHECK(key_of("F12") == GLFW_KEY_F12);
  for (const char* unknown : {"F13", "F0", "F01", "Hyper+Q", "Foo", "", "ctrl+", "++", "é"})
    CHECK_MESSAGE(!lfgl::parse_key_chord(unknown), unknown);
}

TEST_CASE("key names: modifiers in any order and case") {
  const auto save = lfgl::parse_key_chord("ctrl+s");
  REQUIRE(save);
  CHECK((save->key == GLFW_KEY_S && save->ctrl && !save->shift && !save->alt));
  const auto quit = lfgl::parse_key_chord("Shift+CTRL+q");
  REQUIRE(quit);
  CHECK((quit->key == GLFW_KEY_Q && quit->ctrl && quit->shift && !quit->alt));
  const auto alt = lfgl::parse_key_chord("Alt+F4");
  REQUIRE(alt);
  CHECK((alt->key == GLFW_KEY_F4 && alt->alt && !alt->ctrl));
}

TEST_CASE("key names: the kiosk script reads the viewer's spellings, and names the valid ones") {
  const auto steps = lfapp::vote::parse_script("key escape enter ctrl+shift+q f11\n", "s.txt");
  REQUIRE(steps.size() == 1);
  REQUIRE(steps[0].keys.size() == 4);
  CHECK(steps[0].keys[0].key == GLFW_KEY_ESCAPE);
  CHECK(steps[0].keys[2].ctrl);
  const std::string expected = std::string("unknown key 'Hyper' (valid: ") + lfgl::kKeyNames + ")";
  CHECK_THROWS_WITH_AS(lfapp::vote::parse_script("key Hyper\n", "s.txt"),
                       doctest::Contains(expected.c_str()), lf::InputError);
}
