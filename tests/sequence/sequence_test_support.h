#pragma once

#include <functional>
#include <string>

#include "core/error.h"

namespace flypath::sequence::testing {

// The whole text of the Error `run` throws ("" and a failure if it throws nothing).
inline std::string errorText(const std::function<void()>& run) {
  try {
    run();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace flypath::sequence::testing
