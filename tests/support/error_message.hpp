// What a call's std::invalid_argument says, for tests of the messages bad parameters get.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace divesim::test_support {

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace divesim::test_support
