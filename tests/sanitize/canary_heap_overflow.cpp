// Sanitizer canary (tests/sanitize/CMakeLists.txt): reads one int past the end of a heap
// array of N ints (N from the command line, so the compiler cannot see the bound). Under
// AddressSanitizer this is reported as a heap-buffer-overflow and the test passes; without
// it the read goes unnoticed and the test fails.

#include <cstdio>
#include <cstdlib>
#include <memory>

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 8;
  if (count <= 0) return 2;
  const std::unique_ptr<int[]> values(new int[static_cast<size_t>(count)]());
  volatile int index = count;  // one past the end
  const int read = values[index];
  std::printf("read %d past the end without a sanitizer report\n", read);
  return 0;
}
