// Keys of the voting kiosk and the script format of scripted sessions.
#include <GLFW/glfw3.h>
#include <doctest/doctest.h>

#include "lfview/util/error.hpp"
#include "vote/vote_input.hpp"
#include "vote/vote_script.hpp"

using lf::KioskState;
using lfapp::vote::Action;
using lfapp::vote::command_for_key;
using lfapp::vote::KeyPress;

TEST_CASE("vote keys: 1-7 and arrows on the scale, Enter goes on, only the chord quits") {
  for (int k = 0; k < 7; ++k) {
    const auto c = command_for_key({GLFW_KEY_1 + k}, KioskState::Trial);
    CHECK(c.action == Action::Select);
    CHECK(c.value == k - 3);
    CHECK(command_for_key({GLFW_KEY_KP_1 + k}, KioskState::Trial).value == k - 3);
  }
  CHECK(command_for_key({GLFW_KEY_8}, KioskState::Trial).action == Action::None);
  CHECK(command_for_key({GLFW_KEY_LEFT}, KioskState::Trial).value == -1);
  CHECK(command_for_key({GLFW_KEY_RIGHT}, KioskState::Trial).value == 1);
  CHECK(command_for_key({GLFW_KEY_ENTER}, KioskState::Trial).action == Action::Vote);
  CHECK(command_for_key({GLFW_KEY_KP_ENTER}, KioskState::Start).action == Action::Start);
  CHECK(command_for_key({GLFW_KEY_ENTER}, KioskState::TrainingDone).action == Action::Start);
  CHECK(command_for_key({GLFW_KEY_ENTER}, KioskState::SaveFailed).action == Action::Retry);
  for (auto s : {KioskState::Start, KioskState::Trial, KioskState::Interstitial, KioskState::End}) {
    CHECK(command_for_key({GLFW_KEY_ESCAPE}, s).action == Action::None);
    CHECK(command_for_key({GLFW_KEY_Q, true, false, false}, s).action == Action::None);
    CHECK(command_for_key({GLFW_KEY_Q, true, true, false}, s).action == Action::Quit);
  }
  for (int key : {GLFW_KEY_1, GLFW_KEY_ENTER, GLFW_KEY_LEFT})
    CHECK(command_for_key({key}, KioskState::Interstitial).action == Action::None);
  const auto quit = lfgl::parse_key_chord(lfapp::vote::kQuitChord);
  REQUIRE(quit);
  CHECK(command_for_key(*quit, KioskState::Trial).action == Action::Quit);
}

TEST_CASE("vote script: commands parse, mistakes name the line") {
  const auto steps = lfapp::vote::parse_script(
      "# a session\nkey Enter\nwait 1200  # look\nvote +2\nclick score:-3\nclick vote\nshot a.png\n"
      "fsize-limit 300\nfsize-limit none\npause\n",
      "s.txt");
  REQUIRE(steps.size() == 9);
  CHECK(steps[0].kind == lfapp::vote::ScriptStep::Kind::Key);
  CHECK(steps[1].number == 1200);
  CHECK(steps[1].line == 3);
  CHECK(steps[2].number == 2);
  CHECK(steps[3].text == "score:-3");
  CHECK(steps[6].number == 300);
  CHECK(steps[7].number == -1);
  CHECK(steps[8].kind == lfapp::vote::ScriptStep::Kind::Pause);
  using doctest::Contains;
  CHECK_THROWS_WITH_AS(lfapp::vote::parse_script("wait\n", "s.txt"),
                       Contains("s.txt:1: 'wait' takes one argument"), lf::InputError);
  CHECK_THROWS_WITH_AS(lfapp::vote::parse_script("\nvote 4\n", "s.txt"),
                       Contains("s.txt:2: 'vote 4': the score"), lf::InputError);
  CHECK_THROWS_WITH_AS(lfapp::vote::parse_script("click score:9\n", "s.txt"),
                       Contains("cannot click 'score:9'"), lf::InputError);
  CHECK_THROWS_WITH_AS(lfapp::vote::parse_script("jump\n", "s.txt"),
                       Contains("s.txt:1: unknown command 'jump'"), lf::InputError);
  CHECK_THROWS_WITH_AS(lfapp::vote::parse_script("key Foo\n", "s.txt"),
                       Contains("unknown key 'Foo'"), lf::InputError);
}
