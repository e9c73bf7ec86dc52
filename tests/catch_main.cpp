// Catch2's main, compiled from the header for cross builds (Debian's libCatch2WithMain.a is
// built for the build machine).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
