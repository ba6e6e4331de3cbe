# Unit and end-to-end tests (doctest), each test case registered with CTest.
include(${doctest_DIR}/doctest.cmake)
# One folder per room of core (util, image, render, view, synth, study, analysis),
# app/ for the binary's own parts, e2e/ for tests that run the lfview binary.
file(GLOB LFVIEW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/image/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/view/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/synth/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/study/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.cpp)
add_executable(lfview_tests ${LFVIEW_TEST_SOURCES} support/test_main.cpp support/run_command.cpp
  support/light_fields.cpp support/vote_fixture.cpp support/spawn.cpp)
target_include_directories(lfview_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/core/src)  # internal headers (exact cost comparison) tested directly
# Each target names what it uses itself: the tests call TBB (parallel_for,
# global_control) and nlohmann/json (sidecars, sessions) directly.
target_link_libraries(lfview_tests PRIVATE lfview_app doctest::doctest TBB::tbb
  nlohmann_json::nlohmann_json PkgConfig::STB PkgConfig::SPNG PkgConfig::DEFLATE)
add_dependencies(lfview_tests lfview)
set_target_properties(lfview_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
# The tests' own code is glue around what they test (core and app keep their
# optimisation): -O1 compiles it a third faster than Release's -O3, which
# keeps CI under its 30 minutes.
target_compile_options(lfview_tests PRIVATE $<$<CONFIG:Release>:-O1>)
# The shared data (never in the repo): ../shared beside the checkout, or set
# LFVIEW_SHARED_DIR for a checkout elsewhere (a git worktree). Tests that need
# it fail or are reported as skipped without it.
set(LFVIEW_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared data folder (data/real, data/pc)")
# Paths the tests need: the binary under test, the shared data, a scratch dir.
set(LFVIEW_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared data (../shared of the checkout)")
target_compile_definitions(lfview_tests PRIVATE
  LFVIEW_BINARY="$<TARGET_FILE:lfview>"
  LFVIEW_SHARED_DIR="${LFVIEW_SHARED_DIR}"
  LFVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LFVIEW_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
# A test that cannot test here (support/skip.hpp) is reported as skipped.
doctest_discover_tests(lfview_tests PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED: ")
include(${CMAKE_CURRENT_SOURCE_DIR}/screenshots.cmake)
