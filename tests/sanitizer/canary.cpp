// Built only in the sanitizer presets, and expected to fail (CTest WILL_FAIL): a heap read
// one past the end and a signed overflow, with the index and operand from the command line
// so that nothing is folded at compile time. If this test "passes" (the program exits 0),
// the sanitizers are not active and the sanitized run of the suite proves nothing.
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  std::vector<int> v(4, 1);
  const int* p = v.data();
  const int i = argc > 1 ? std::atoi(argv[1]) : 4;
  int x = p[i];  // index 4: one past the end
  const int big = argc > 2 ? std::atoi(argv[2]) : 2147483647;
  x += big + 1;  // signed overflow
  return x == 12345 ? 1 : 0;
}
