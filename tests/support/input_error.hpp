#pragma once
//! The message of the InputError that f() throws, or "" when it throws none:
//! the tests that check a refusal names its keys.
#include <string>

#include "core/errors.hpp"

namespace virial::test {

template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace virial::test
