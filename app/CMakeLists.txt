# app: the single binary `lfview` (CLI, viewer, voting, headless).
# Everything but main.cpp goes into lfview_app, which the tests link too.
file(GLOB_RECURSE LFVIEW_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM LFVIEW_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(lfview_app STATIC ${LFVIEW_APP_SOURCES})
target_include_directories(lfview_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lfview_app PUBLIC lfview_core CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(lfview_app PRIVATE $<$<CONFIG:Release>:-O2>)

add_executable(lfview main.cpp)
target_link_libraries(lfview PRIVATE lfview_app)
