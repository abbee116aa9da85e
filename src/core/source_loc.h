#pragma once

#include <string>

namespace flypath {

// Where a value came from in an input file. Line and column are 1-based; 0 means unknown
// (for instance a value built in code rather than parsed).
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;

  // "file:line:col", "file:line" or "file", whatever is known.
  std::string toString() const;
};

}  // namespace flypath
