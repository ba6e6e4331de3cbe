# app: the single binary `lfview` (CLI, viewer, voting, headless).
file(GLOB_RECURSE LFVIEW_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(lfview ${LFVIEW_APP_SOURCES})
target_include_directories(lfview PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lfview PRIVATE lfview_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(lfview PRIVATE $<$<CONFIG:Release>:-O2>)
