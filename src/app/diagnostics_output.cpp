#include "app/diagnostics_output.h"

#include <cstdio>

namespace flypath::app {

void printError(const Error& error) {
  for (const Diagnostic& d : error.diagnostics())
    std::fprintf(stderr, "%s\n", d.toString().c_str());
}

void printWarning(const SourceLoc& loc, const std::string& message) {
  std::fprintf(stderr, "%s: warning: %s\n", loc.toString().c_str(), message.c_str());
}

}  // namespace flypath::app
