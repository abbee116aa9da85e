#pragma once

#include <string>

#include "core/error.h"

namespace flypath::app {

// Prints every diagnostic of `error` to stderr, one "file:line:col: error: ..." line each.
void printError(const Error& error);

// "file:line:col: warning: message" on stderr.
void printWarning(const SourceLoc& loc, const std::string& message);

}  // namespace flypath::app
