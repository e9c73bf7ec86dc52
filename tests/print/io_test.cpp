// operator<< (hamilton/io.hpp) and, when the build found {fmt}, fmt::format
// (hamilton/fmt.hpp) print every type in the labelled form written out in cases.hpp.
#include <sstream>
#include <string>

#include <hamilton/io.hpp>
#if defined(HAMILTON_TEST_FMT)
#include <hamilton/fmt.hpp>
#endif

#include "../catch.hpp"
#include "cases.hpp"

TEST_CASE("operator<< prints every type labelled and in an explicit order", "[io]") {
  const auto cases = print_test::default_cases([](const auto& v) {
    std::ostringstream os;
    os << v;
    return os.str();
  });
  for (const auto& c : cases) CHECK(c.got == c.expected);
}

TEST_CASE("operator<< follows the stream's own formatting flags", "[io]") {
  std::ostringstream os;
  os.precision(3);
  os << std::fixed << hamilton::Vector3<double>(1, 0.5, -0.25);
  CHECK(os.str() == "(x=1.000, y=0.500, z=-0.250)");
}

#if defined(HAMILTON_TEST_FMT)
TEST_CASE("fmt::format prints every type as operator<< does", "[io][fmt]") {
  for (const auto& c :
       print_test::default_cases([](const auto& v) { return fmt::format("{}", v); })) {
    CHECK(c.got == c.expected);
  }
}

TEST_CASE("fmt::format applies the specification to every scalar", "[io][fmt]") {
  for (const auto& c :
       print_test::precision_cases([](const auto& v) { return fmt::format("{:.3f}", v); })) {
    CHECK(c.got == c.expected);
  }
  // Width and alignment apply per scalar too, and the result composes with other text.
  CHECK(fmt::format("q = {:>5}!", hamilton::Vector2<double>(1, 2)) == "q = (x=    1, y=    2)!");
}

TEST_CASE("fmt::format formats an enumeration's name as a string", "[io][fmt]") {
  for (const auto& c :
       print_test::enum_width_cases([](const auto& v) { return fmt::format("{:>10}", v); })) {
    CHECK(c.got == c.expected);
  }
}
#endif
