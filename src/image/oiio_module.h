#pragma once

// Loading flypath's OpenImageIO module (flypath_oiio.so, image/oiio_module_abi.h) when a
// process first needs it. Loading Debian's libOpenImageIO and the ~260 shared libraries it
// pulls in costs about 0.3 s of CPU and 130 MB of memory before any work, so it happens only
// when an image is read or written through OpenImageIO, never for commands that do not.

#include <string>
#include <thread>
#include <vector>

#include "image/oiio_module_abi.h"

namespace flypath::image {

// The module's table, loaded by the first call in the process (dlopen, thread-safe: other
// threads wait for it) and kept until the process ends. Where from, in this order: the file
// $FLYPATH_OIIO_MODULE names (only that one, when set), `flypath_oiio.so` in the folder of the
// running program (an installed flypath), the module's place in the build tree flypath was
// built in (the programs and test executables of a build). Throws IoError (exit status 1)
// located at the path tried when the module is missing or broken (no such file, dlopen's
// error, no entry point, another ABI version); every later call throws the same error.
const FlypathOiioModule& oiioModule();

// The files oiioModule() looks at, in its order.
std::vector<std::string> oiioModuleCandidates();

// Starts loading the module on a background thread, for a command that will need it (render
// writing frames) and has other work to do meanwhile (scene loading, tessellation, the BVH).
// An error is kept for oiioModule() to throw where the module is used. The destructor waits
// for the loading to end (a process must not exit while dlopen runs).
class OiioModulePreload {
 public:
  OiioModulePreload();
  ~OiioModulePreload();
  OiioModulePreload(const OiioModulePreload&) = delete;
  OiioModulePreload& operator=(const OiioModulePreload&) = delete;

 private:
  std::thread thread_;
};

// A FlypathOiioText that fills a std::string.
class OiioText {
 public:
  OiioText();
  OiioText(const OiioText&) = delete;
  OiioText& operator=(const OiioText&) = delete;
  FlypathOiioText* sink() { return &sink_; }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  FlypathOiioText sink_;
};

}  // namespace flypath::image
