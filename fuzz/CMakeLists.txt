# libFuzzer targets (HAMILTON_BUILD_FUZZERS; Clang with its runtimes, Debian's
# libclang-rt-16-dev), one per conversion family. Each decodes raw bytes into inputs of
# every magnitude (raw bit patterns, NaN and infinities included, and "nice" values that
# reach exact special cases) and aborts when an invariant breaks. scripts/fuzz runs each
# for a bounded time from its seed corpus in fuzz/corpus/<target>.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HAMILTON_BUILD_FUZZERS needs Clang (libFuzzer)")
endif()
foreach(target matrix euler rotation_vector two_vectors interpolation lie alignment mrp se2 sim3 se23)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE hamilton::hamilton)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
