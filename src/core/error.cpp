#include "core/error.h"

#include <utility>

namespace flypath {

std::string SourceLoc::toString() const {
  std::string text = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    text += ':' + std::to_string(line);
    if (column > 0) text += ':' + std::to_string(column);
  }
  return text;
}

std::string Diagnostic::toString() const {
  return loc.toString() + ": error: " + message;
}

namespace {
std::string joinDiagnostics(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) {
    if (!text.empty()) text += '\n';
    text += d.toString();
  }
  return text;
}
}  // namespace

Error::Error(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

Error::Error(SourceLoc loc, std::string message)
    : Error(std::vector<Diagnostic>{Diagnostic{std::move(loc), std::move(message)}}) {}

}  // namespace flypath
