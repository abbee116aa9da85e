// Sanitizer canary (tests/sanitize/CMakeLists.txt): adds N to INT_MAX - 1 in int (N from the
// command line, so the compiler cannot fold it), undefined behaviour for N >= 2. Under
// UndefinedBehaviorSanitizer this is reported as "runtime error: signed integer overflow"
// and the test passes; without it the sum wraps silently and the test fails.

#include <cstdio>
#include <cstdlib>

#include <climits>

int main(int argc, char** argv) {
  volatile int step = argc > 1 ? std::atoi(argv[1]) : 2;
  const int start = INT_MAX - 1;
  const int sum = start + step;
  std::printf("INT_MAX - 1 + %d = %d without a sanitizer report\n", static_cast<int>(step), sum);
  return 0;
}
