#include "vote/vote_input.hpp"

#include <GLFW/glfw3.h>

namespace lfapp::vote {

Command command_for_key(const KeyPress& p, lf::KioskState state) {
  using S = lf::KioskState;
  if (p.key == GLFW_KEY_Q && p.ctrl && p.shift && !p.alt) return {Action::Quit};
  if (p.ctrl || p.alt) return {};  // no other chords: a stray modifier does nothing
  const bool enter = p.key == GLFW_KEY_ENTER || p.key == GLFW_KEY_KP_ENTER;
  switch (state) {
    case S::Start:
    case S::TrainingDone:
      return enter ? Command{Action::Start} : Command{};
    case S::Trial:
      if (enter) return {Action::Vote};
      if (p.key == GLFW_KEY_LEFT) return {Action::Nudge, -1};
      if (p.key == GLFW_KEY_RIGHT) return {Action::Nudge, +1};
      for (int base : {GLFW_KEY_1, GLFW_KEY_KP_1})
        if (p.key >= base && p.key < base + 7)
          return {Action::Select, p.key - base + lf::kMinScore};
      return {};
    case S::SaveFailed:
      return enter ? Command{Action::Retry} : Command{};
    case S::Interstitial:  // input is ignored while the screen is gray
    case S::End:
      return {};
  }
  return {};
}

bool apply(lf::Kiosk& k, const Command& c) {
  switch (c.action) {
    case Action::Start:
      return k.start();
    case Action::Select:
      return k.select(c.value);
    case Action::Nudge:
      return k.nudge(c.value);
    case Action::Vote:
      return k.vote();
    case Action::Retry:
      return k.retry();
    case Action::Quit:
    case Action::None:
      return false;
  }
  return false;
}

}  // namespace lfapp::vote
