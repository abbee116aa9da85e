#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "core/source_loc.h"

namespace flypath {

// One problem in the user's input, with where it is.
struct Diagnostic {
  SourceLoc loc;
  std::string message;  // "what is wrong; what is allowed"

  // "file:line:col: error: message"
  std::string toString() const;
};

// The error type of all flypath library code. It carries one or more located diagnostics so
// a loader can report every problem of a file in one run; only main() prints and exits.
class Error : public std::runtime_error {
 public:
  explicit Error(std::vector<Diagnostic> diagnostics);
  Error(SourceLoc loc, std::string message);

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// Thrown for failures of the environment rather than of the input (an unwritable folder, a
// full disk); exit status 1 rather than 2.
class IoError : public Error {
 public:
  using Error::Error;
};

}  // namespace flypath
