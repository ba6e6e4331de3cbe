cmake_minimum_required(VERSION 3.25)
project(lfview VERSION 0.1.0 LANGUAGES C CXX)

# lfview: one binary (app/) on top of a GL-free core library (core/).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# The binary lands at build/lfview, where the README and the tests expect it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Partial aggregate initialisation (`DmParams{view}`) leaves the other members
# at their defaults on purpose, so -Wextra's missing-field warning is off.
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
include(cmake/sanitizers.cmake)

include(third_party/dependencies.cmake)

add_subdirectory(core)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(LFVIEW_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
