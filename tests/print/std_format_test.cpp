// std::format of hamilton's types (hamilton/io.hpp's std::formatter). Debian 12's only
// <format> is libc++ 16's, behind -fexperimental-library, so this test is a plain
// program built with clang++-16 -stdlib=libc++ (Catch2 is built against libstdc++):
// it prints each mismatch and returns the number of them.
#include <cstdio>
#include <format>
#include <string>

#include <hamilton/io.hpp>

#include "cases.hpp"

static_assert(HAMILTON_HAS_STD_FORMAT == 1, "this build must provide hamilton's std::formatter");

int main() {
  int failures = 0;
  int checked = 0;
  auto check = [&](const std::vector<print_test::Case>& cases) {
    for (const auto& c : cases) {
      ++checked;
      if (c.got != c.expected) {
        ++failures;
        std::printf("MISMATCH: got \"%s\", expected \"%s\"\n", c.got.c_str(), c.expected.c_str());
      }
    }
  };
  check(print_test::default_cases([](const auto& v) { return std::format("{}", v); }));
  check(print_test::precision_cases([](const auto& v) { return std::format("{:.3f}", v); }));
  check(print_test::enum_width_cases([](const auto& v) { return std::format("{:>10}", v); }));
  check({{std::format("q = {:>5}!", hamilton::Vector2<double>(1, 2)), "q = (x=    1, y=    2)!"}});
  std::printf("std::format: %d of %d cases as expected\n", checked - failures, checked);
  return failures;
}
