# Canaries of the sanitizer builds (tools/test.sh --sanitize, --sanitize=quick; CI): two tiny
# programs that do, on purpose, what the sanitizers exist to catch, registered as tests that
# pass only when the sanitizer's report is in their output. A sanitizer build that silently
# lost its -fsanitize flags (a toolchain file, a cache entry, a target's own options) still
# runs every other test green; these two then fail. Built only in sanitizer builds.
if(FLYPATH_BUILD_TESTS AND (FLYPATH_SANITIZE OR FLYPATH_FUZZ))
  add_executable(sanitizer_canary_heap_overflow canary_heap_overflow.cpp)
  add_executable(sanitizer_canary_signed_overflow canary_signed_overflow.cpp)
  foreach(canary heap_overflow signed_overflow)
    target_link_libraries(sanitizer_canary_${canary} PRIVATE flypath_warnings)
  endforeach()
  # The report's own words: ASan's error class and UBSan's "runtime error" with its check.
  add_test(NAME sanitizer_canary.heap_buffer_overflow COMMAND sanitizer_canary_heap_overflow 8)
  set_tests_properties(sanitizer_canary.heap_buffer_overflow PROPERTIES
    PASS_REGULAR_EXPRESSION "ERROR: AddressSanitizer: heap-buffer-overflow.*READ of size 4")
  add_test(NAME sanitizer_canary.signed_overflow COMMAND sanitizer_canary_signed_overflow 2)
  set_tests_properties(sanitizer_canary.signed_overflow PROPERTIES
    PASS_REGULAR_EXPRESSION
      "canary_signed_overflow.cpp:[0-9]+:[0-9]+: runtime error: signed integer overflow")
endif()
