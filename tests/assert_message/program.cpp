// A program whose index check fails at run time: the default HAMILTON_ASSERT must print
// "hamilton: <file>:<line>: <message>" with the message's text on stderr and abort
// (tests/assert_message/run.cmake checks both). The check is active in every build type.
#undef NDEBUG
#include <hamilton/vector3.hpp>

int main(int argc, char**) {
  const hamilton::Vector3<double> v{1, 2, 3};
  // argc + 2 is 3 when run without arguments: one past the end, not known at compile time.
  return static_cast<int>(v[static_cast<std::size_t>(argc) + 2]);
}
