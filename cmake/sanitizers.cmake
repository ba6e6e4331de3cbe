# Sanitizer and fuzzer builds (scripts/sanitize.sh, scripts/fuzz.sh; docs/sanitizers.md).
#   -DLFVIEW_SANITIZE=address,undefined   the whole suite under ASan + UBSan
#   -DLFVIEW_SANITIZE=thread              ThreadSanitizer
#   -DLFVIEW_FUZZ=ON (clang only)         also the libFuzzer targets of tests/fuzz/
# scripts/sanitize.sh configures build-asan/ (clang-14, ASan+UBSan+fuzzers: one
# build serves the suite and the fuzzers) and build-tsan/ (clang-14, TSan).
# Every finding stops the program (-fno-sanitize-recover): UB fails a test, it is not a warning.
set(LFVIEW_SANITIZE "" CACHE STRING "Build with -fsanitize=THIS (address,undefined or thread)")
option(LFVIEW_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; implies ASan+UBSan)" OFF)

if(LFVIEW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "LFVIEW_FUZZ needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  if(NOT LFVIEW_SANITIZE)
    set(LFVIEW_SANITIZE "address,undefined")
  endif()
  # Everything is instrumented for coverage; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(LFVIEW_SANITIZE)
  add_compile_options(-fsanitize=${LFVIEW_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${LFVIEW_SANITIZE})
  # oneTBB's inline headers are instrumented but libtbb.so is not: see docs/sanitizers.md.
  if(LFVIEW_SANITIZE MATCHES "thread")
    add_compile_definitions(LFVIEW_TSAN=1)
  endif()
endif()
