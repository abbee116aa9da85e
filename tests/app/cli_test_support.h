#pragma once

// Running the real `flypath` program (FLYPATH_BINARY) in end-to-end tests: a fixture with a
// fresh work folder under the system's temporary directory, and small text helpers.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

namespace flypath::testing {

namespace fs = std::filesystem;

const char* const kHeader = "frame,time,t,s,x,y,z,gx,gy,gz,ux,uy,uz,speed,fov";
const std::vector<std::string> kColumns = {"frame", "time", "t",  "s",  "x",  "y",     "z",  "gx",
                                           "gy",    "gz",   "ux", "uy", "uz", "speed", "fov"};

inline std::string examplePath(const std::string& name) {
  // Appended in place: GCC 12 at -O1 warns (-Warray-bounds, a false positive) on the inlined
  // temporaries of std::string(...) + "..." + name in a unity batch.
  std::string path = FLYPATH_SOURCE_DIR;
  path += "/paths/";
  path += name;
  return path;
}

inline std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void writeFile(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

// The OpenImageIO module this build made: flypath finds it there (image/oiio_module.h) when
// none is beside the program.
inline fs::path oiioModulePath() {
  return fs::path(FLYPATH_BINARY).parent_path().parent_path() / "image" / "flypath_oiio.so";
}

inline std::string shellQuote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) result.push_back(line);
  return result;
}

inline std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) fields.push_back(field);
  if (!line.empty() && line.back() == separator) fields.push_back("");
  return fields;
}

// The whole text must be a number; returns NaN otherwise.
inline double parseNumber(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  return (!text.empty() && end == text.c_str() + text.size()) ? value : NAN;
}

struct RunResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string describe(const RunResult& run) {
  return "status " + std::to_string(run.status) + "\nstdout:\n" + run.out.substr(0, 2000) +
         "\nstderr:\n" + run.err;
}

// Starts the flypath binary with `arguments` without waiting, as the leader of its own
// process group (so that a test can signal it and its children), stdout and stderr to
// `ioFolder`/TAG.out and TAG.err; returns its pid.
inline pid_t startFlypath(const fs::path& ioFolder, const std::vector<std::string>& arguments,
                          const std::string& tag = "bg") {
  const std::string out = (ioFolder / (tag + ".out")).string();
  const std::string err = (ioFolder / (tag + ".err")).string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    std::vector<char*> argv;
    std::string binary = FLYPATH_BINARY;
    argv.push_back(binary.data());
    std::vector<std::string> copy = arguments;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

// Waits for `pid`: its exit status, or 1000 + the signal that ended it.
inline int waitExitStatus(pid_t pid) {
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : (WIFSIGNALED(raw) ? 1000 + WTERMSIG(raw) : -1);
}

class FlypathCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = std::string("flypath_cli_test_") + std::to_string(::getpid()) + "_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = fs::temp_directory_path() / name;
    fs::remove_all(root_);
    fs::create_directories(root_ / "io");
    work_ = root_ / "work";
    fs::create_directories(work_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A copy of flypath and of its OpenImageIO module (which it finds beside itself) in this
  // test's own folder, for running flypath as another user (setpriv) wherever the build tree
  // is: that user may not reach the build tree's folders (a checkout under a private home or
  // mktemp -d folder), the test's folder is opened to them (0755). Returns the program's path.
  fs::path flypathForOtherUsers() const {
    const fs::path bin = root_ / "bin";
    fs::create_directories(bin);
    fs::copy_file(FLYPATH_BINARY, bin / "flypath", fs::copy_options::overwrite_existing);
    fs::copy_file(oiioModulePath(), bin / "flypath_oiio.so", fs::copy_options::overwrite_existing);
    for (const fs::path& folder : {root_, bin})
      fs::permissions(folder, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
    return bin / "flypath";
  }

  // Runs flypath with `args`, capturing its output streams and exit status.
  RunResult run(const std::vector<std::string>& args) const { return runAs({}, args); }

  // The same, as another user: `setpriv` with `setprivArgs` (e.g. --reuid=65534
  // --regid=65534 --clear-groups) runs flypath; no arguments runs it directly.
  RunResult runAs(const std::vector<std::string>& setprivArgs,
                  const std::vector<std::string>& args) const {
    std::vector<std::string> prefix;
    if (!setprivArgs.empty()) {
      prefix.push_back("setpriv");
      prefix.insert(prefix.end(), setprivArgs.begin(), setprivArgs.end());
    }
    return runProgram(prefix, FLYPATH_BINARY, args);
  }

  // Runs `program` with `args` after the words of `prefix` (a launcher and its arguments:
  // `env NAME=value`, `setpriv ...`; none runs it directly), capturing its output streams and
  // exit status.
  RunResult runProgram(const std::vector<std::string>& prefix, const std::string& program,
                       const std::vector<std::string>& args) const {
    std::string command;
    for (const std::string& word : prefix) command += shellQuote(word) + " ";
    command += shellQuote(program);
    for (const std::string& arg : args) command += " " + shellQuote(arg);
    const fs::path out = root_ / "io" / "stdout";
    const fs::path err = root_ / "io" / "stderr";
    command += " >" + shellQuote(out.string()) + " 2>" + shellQuote(err.string());
    const int raw = std::system(command.c_str());
    RunResult result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.out = readFile(out);
    result.err = readFile(err);
    return result;
  }

  // The names in the work folder.
  std::set<std::string> workFiles() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(work_))
      names.insert(entry.path().filename().string());
    return names;
  }

  fs::path root_;
  fs::path work_;  // the folder the tests write into
};

}  // namespace flypath::testing
