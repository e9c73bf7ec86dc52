find_package(Catch2 2.13 REQUIRED)

# Compile-only: a library of static_asserts over the constexpr surface. Building it is
# the test, with every compiler CI uses.
add_library(hamilton_constexpr_test OBJECT static/constexpr_test.cpp)
target_link_libraries(hamilton_constexpr_test PRIVATE hamilton::hamilton)

# One executable per area.
foreach(area math quaternion rotation eigen)
  add_executable(${area}_test ${area}_test.cpp)
  target_link_libraries(${area}_test PRIVATE hamilton::hamilton Catch2::Catch2WithMain)
  add_test(NAME ${area} COMMAND ${area}_test)
  set_tests_properties(${area} PROPERTIES ENVIRONMENT "HAMILTON_TEST_SEED=20261213")
endforeach()

add_subdirectory(consumer)
