#pragma once

// Output files that appear whole or not at all: everything is written to a temporary file
// in the target's folder and renamed over the target only when complete, so an interrupted
// or failed run never leaves a partial file under the target's name.

#include <fstream>
#include <string>

namespace flypath {

class AtomicFile {
 public:
  // Opens a temporary file beside `path` (same folder, so the rename stays on one file
  // system). Throws IoError if the folder is missing or unwritable.
  explicit AtomicFile(std::string path, bool binary = false);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  const std::string& temporaryPath() const { return temporaryPath_; }

  // Flushes, closes and renames the temporary file to the target. Throws IoError on a write
  // failure (such as a full disk), leaving the target untouched.
  void commit();

 private:
  std::string path_;
  std::string temporaryPath_;
  std::ofstream out_;
  bool committed_ = false;
};

// A unique temporary name in the folder of `path`: "<folder>/.<name>.tmp-<pid>-<n>".
std::string temporaryPathFor(const std::string& path);

// Renames `from` to `to`, replacing `to`; throws IoError on failure.
void renameReplacing(const std::string& from, const std::string& to);

}  // namespace flypath
