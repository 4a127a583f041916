// The sanitizer job's self-check (tests/sanitize/run.sh): one deliberate error of each kind the
// job must catch, built with the instrumented tree's flags. run.sh runs each kind and requires a
// halted process and a report naming it; a job whose flags or report collection had silently
// stopped working would otherwise pass as "zero reports".
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace {
void* volatile leaked = nullptr;  // volatile: the optimiser keeps the store and the lost pointer
volatile int big = std::numeric_limits<int>::max();
}  // namespace

int main(int argc, char** argv) {
  const char* kind = argc > 1 ? argv[1] : "";
  if (std::strcmp(kind, "heap-use-after-free") == 0) {  // AddressSanitizer
    int* p = new int[4]{1, 2, 3, 4};
    delete[] p;
    return p[argc - 1];
  }
  if (std::strcmp(kind, "leak") == 0) {  // LeakSanitizer, at exit
    leaked = std::malloc(64);
    leaked = nullptr;
    return 0;
  }
  if (std::strcmp(kind, "signed-integer-overflow") == 0) {  // UBSan
    const int sum = big + argc;
    return sum == 0;
  }
  std::fprintf(stderr, "usage: sanitize_canary heap-use-after-free|leak|signed-integer-overflow\n");
  return 2;
}
