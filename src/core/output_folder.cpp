#include "core/output_folder.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace flypath {

namespace {

namespace fs = std::filesystem;

// Removes the folders this call created, innermost first; rmdir() only removes empty ones, so
// whatever another process has put there meanwhile stays.
void removeCreated(const std::vector<std::string>& created) {
  for (auto it = created.rbegin(); it != created.rend(); ++it) ::rmdir(it->c_str());
}

[[noreturn]] void fail(const std::string& file, const std::vector<std::string>& created,
                       const std::string& reason) {
  removeCreated(created);
  throw IoError(SourceLoc{file, 0, 0}, "cannot write the file: " + reason);
}

}  // namespace

PreparedFolder prepareOutputFolder(const std::string& file) {
  PreparedFolder result;
  const fs::path folder = fs::path(file).parent_path();
  result.folder = folder.empty() ? std::string(".") : folder.string();

  // Each prefix of the folder, outermost first: kept if it is a folder, created if missing.
  fs::path prefix;
  for (const fs::path& component : folder) {
    prefix /= component;
    const std::string name = prefix.string();
    struct stat info {};
    if (::stat(name.c_str(), &info) == 0) {
      if (!S_ISDIR(info.st_mode)) fail(file, result.created, name + " is a file, not a folder");
      continue;
    }
    if (const int code = errno; code != ENOENT)
      fail(file, result.created, "cannot reach the folder " + name + ": " + std::strerror(code));
    if (::mkdir(name.c_str(), 0777) == 0) {
      result.created.push_back(name);
      continue;
    }
    // Another process (a second shard starting at the same time) may have just created it.
    const int code = errno;
    if (code == EEXIST && ::stat(name.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) continue;
    fail(file, result.created, "cannot create the folder " + name + ": " + std::strerror(code));
  }

  // The folder must take a file: try one (O_EXCL, never someone else's) and remove it.
  const std::string probe = temporaryPathFor(file);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int code = errno;
    fail(file, result.created,
         "cannot create a file in the folder " + result.folder + ": " + std::strerror(code));
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return result;
}

}  // namespace flypath
