# libFuzzer targets (clang, ASan + UBSan): configured by -DLFVIEW_FUZZ=ON in
# build-asan/ (scripts/sanitize.sh asan; scripts/fuzz.sh NAME SECONDS).
# Each target's seed corpus is corpus/NAME/ (committed, with every crash found
# kept as a regression input); `ctest -L fuzz` runs each briefly over it.
enable_testing()
set(LFVIEW_FUZZ_TARGETS image session plan scene votes viewer_script kiosk_script calibration)
set(LFVIEW_FUZZ_SMOKE_SECONDS 3 CACHE STRING "Seconds each fuzz target runs in ctest -L fuzz")
foreach(name IN LISTS LFVIEW_FUZZ_TARGETS)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  if(name MATCHES "script$")
    target_link_libraries(fuzz_${name} PRIVATE lfview_app)  # the parsers live in app/
  else()
    target_link_libraries(fuzz_${name} PRIVATE lfview_core)
  endif()
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  file(MAKE_DIRECTORY ${work} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  # New inputs go to the work folder (first); the committed corpus is only read.
  add_test(NAME fuzz.${name}
           COMMAND fuzz_${name} -seed=1 -max_total_time=${LFVIEW_FUZZ_SMOKE_SECONDS} -timeout=10
                   -rss_limit_mb=2048 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
                   ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
