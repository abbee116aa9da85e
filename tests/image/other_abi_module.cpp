// A stand-in for the OpenImageIO module of another flypath (image/oiio_module_abi.h), for the
// ABI-mismatch tests of the real binary (tests/app/oiio_loading_test.cpp, OiioLoading.*):
// built twice, as MODULE libraries that link nothing.
// - FLYPATH_TEST_MODULE_SAYS_VERSION=1: a module of table version FLYPATH_TEST_MODULE_VERSION
//   (this flypath's + 1, a newer flypath's) that exports flypath_oiio_module_abi_version.
// - FLYPATH_TEST_MODULE_SAYS_VERSION=0: a module of the time before that function existed,
//   whose entry point returns no table for any version but its own.
// Either way the entry point follows the contract: a table only for its own version.

#include "image/oiio_module_abi.h"

namespace {

constexpr uint32_t kVersion = FLYPATH_TEST_MODULE_VERSION;

FlypathOiioModule makeTable() {
  FlypathOiioModule table{};
  table.abiVersion = kVersion;
  table.size = sizeof(FlypathOiioModule);
  table.openImageIoVersion = "none (a test module)";
  return table;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const FlypathOiioModule* flypath_oiio_module(
    uint32_t abiVersion) {
  static const FlypathOiioModule table = makeTable();
  return abiVersion == kVersion ? &table : nullptr;
}

#if FLYPATH_TEST_MODULE_SAYS_VERSION
extern "C" __attribute__((visibility("default"))) uint32_t flypath_oiio_module_abi_version() {
  return kVersion;
}
#endif
