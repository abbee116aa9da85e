#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace flypath {

std::string temporaryPathFor(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path target(path);
  const std::string name = "." + target.filename().string() + ".tmp-" +
                           std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return (target.parent_path() / name).string();
}

void renameReplacing(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const int code = errno;
    throw IoError(SourceLoc{to, 0, 0}, std::string("cannot write the file: ") + std::strerror(code));
  }
}

AtomicFile::AtomicFile(std::string path, bool binary)
    : path_(std::move(path)), temporaryPath_(temporaryPathFor(path_)) {
  out_.open(temporaryPath_, binary ? std::ios::out | std::ios::binary | std::ios::trunc
                                   : std::ios::out | std::ios::trunc);
  if (!out_) {
    const int code = errno;
    const std::filesystem::path folder = std::filesystem::path(path_).parent_path();
    std::string reason = std::strerror(code);
    if (!folder.empty() && !std::filesystem::is_directory(folder))
      reason = "the folder " + folder.string() + " does not exist";
    throw IoError(SourceLoc{path_, 0, 0}, "cannot write the file: " + reason);
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    if (out_.is_open()) out_.close();
    std::remove(temporaryPath_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail()) {
    std::remove(temporaryPath_.c_str());
    committed_ = true;  // nothing left to clean up
    throw IoError(SourceLoc{path_, 0, 0},
                  "cannot write the file: the write failed (is the disk full?)");
  }
  try {
    renameReplacing(temporaryPath_, path_);
  } catch (...) {
    std::remove(temporaryPath_.c_str());
    committed_ = true;
    throw;
  }
  committed_ = true;
}

}  // namespace flypath
