#include "image/oiio_module.h"

#include <cstdlib>
#include <dlfcn.h>
#include <exception>
#include <filesystem>
#include <optional>
#include <system_error>

#include "core/error.h"

#ifndef FLYPATH_OIIO_MODULE_BUILD_PATH
#define FLYPATH_OIIO_MODULE_BUILD_PATH ""
#endif

namespace flypath::image {

namespace {

constexpr const char* kModuleFileName = "flypath_oiio.so";
constexpr const char* kWhat =
    "cannot load flypath's OpenImageIO module (it reads and writes the images): ";

struct LoadedModule {
  const FlypathOiioModule* module = nullptr;
  std::optional<IoError> error;
};

LoadedModule failure(const std::string& path, const std::string& reason) {
  LoadedModule loaded;
  loaded.error.emplace(SourceLoc{path, 0, 0}, kWhat + reason);
  return loaded;
}

// dlopen, kept to itself (RTLD_LOCAL) and never closed, as OpenImageIO's threads and static
// objects live until the process ends. Lazily bound (RTLD_LAZY), like the libraries a program
// links: RTLD_NOW would bind every symbol of the ~260 libraries OpenImageIO pulls in at once,
// which costs about 0.1 s more CPU; the module itself is linked with --no-undefined.
LoadedModule open(const std::string& path) {
  void* handle = ::dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (!handle) {
    const char* reason = ::dlerror();
    return failure(path, reason ? reason : "dlopen failed");
  }
  ::dlerror();
  void* entry = ::dlsym(handle, FLYPATH_OIIO_MODULE_ENTRY);
  if (!entry)
    return failure(path, std::string("the file has no ") + FLYPATH_OIIO_MODULE_ENTRY +
                             " function, so it is not flypath's module");
  // The module's own version where it says it (image/oiio_module_abi.h), before its table.
  const std::string ours = std::to_string(FLYPATH_OIIO_ABI_VERSION);
  const std::string install = "; install the flypath_oiio.so built with this flypath";
  const auto mismatch = [&](uint32_t theirs) {
    return failure(path, "the module is of another flypath: its table is version " +
                             std::to_string(theirs) + ", this flypath's is version " + ours +
                             install);
  };
  if (void* version = ::dlsym(handle, FLYPATH_OIIO_MODULE_VERSION_ENTRY)) {
    const uint32_t theirs = reinterpret_cast<FlypathOiioModuleVersionEntry>(version)();
    if (theirs != FLYPATH_OIIO_ABI_VERSION) return mismatch(theirs);
  }
  const FlypathOiioModule* module =
      reinterpret_cast<FlypathOiioModuleEntry>(entry)(FLYPATH_OIIO_ABI_VERSION);
  if (!module)
    return failure(path, "the module is of another, older flypath: it has no table of version " +
                             ours + " and does not say which it has" + install);
  if (module->abiVersion != FLYPATH_OIIO_ABI_VERSION) return mismatch(module->abiVersion);
  if (module->size < sizeof(FlypathOiioModule))
    return failure(path, "the module is broken: its table of version " + ours + " has " +
                             std::to_string(module->size) + " bytes, this flypath's " +
                             std::to_string(sizeof(FlypathOiioModule)) + install);
  LoadedModule loaded;
  loaded.module = module;
  return loaded;
}

LoadedModule load() noexcept {
  try {
    const std::vector<std::string> candidates = oiioModuleCandidates();
    for (const std::string& path : candidates) {
      std::error_code code;
      if (std::filesystem::exists(path, code)) return open(path);
    }
    std::string others;
    for (size_t i = 1; i < candidates.size(); ++i)
      others += (others.empty() ? " (nor " : " nor ") + candidates[i];
    if (!others.empty()) others += ")";
    return failure(candidates.front(),
                   "the file does not exist" + others +
                       "; it is built with flypath (target "
                       "flypath_oiio) and installed beside the flypath program");
  } catch (const std::exception& e) {
    return failure(kModuleFileName, e.what());
  }
}

const LoadedModule& loaded() {
  static const LoadedModule module = load();  // once; concurrent callers wait
  return module;
}

}  // namespace

std::vector<std::string> oiioModuleCandidates() {
  const char* chosen = std::getenv("FLYPATH_OIIO_MODULE");
  if (chosen && *chosen) return {chosen};
  std::vector<std::string> candidates;
  std::error_code code;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", code);
  if (!code) candidates.push_back((program.parent_path() / kModuleFileName).string());
  const std::string built = FLYPATH_OIIO_MODULE_BUILD_PATH;
  if (!built.empty() && (candidates.empty() || candidates.front() != built))
    candidates.push_back(built);
  if (candidates.empty()) candidates.push_back(kModuleFileName);
  return candidates;
}

const FlypathOiioModule& oiioModule() {
  const LoadedModule& module = loaded();
  if (!module.module) throw *module.error;
  return *module.module;
}

OiioModulePreload::OiioModulePreload() {
  try {
    thread_ = std::thread([] { loaded(); });
  } catch (const std::system_error&) {
    // No thread: the module loads where it is first used.
  }
}

OiioModulePreload::~OiioModulePreload() {
  if (thread_.joinable()) thread_.join();
}

OiioText::OiioText()
    : sink_{this, [](void* context, const char* text, size_t size) {
              try {
                static_cast<OiioText*>(context)->text_.assign(text, size);
              } catch (...) {
              }
            }} {}

}  // namespace flypath::image
