#pragma once
// One error vocabulary for the whole project (see README "Errors").
#include <stdexcept>
#include <string>

namespace lf {

// Bad input from the user: a parameter out of range, a missing or corrupt file.
// The message is one line that names what is wrong and what is valid; the app
// prints it on stderr and exits with status 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lf
