#pragma once
// The message of the lf::InputError a call throws ("" when it throws none),
// for tests of one-line errors called straight from core.
#include <functional>
#include <string>

#include "lfview/util/error.hpp"

namespace lftest {

inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace lftest
