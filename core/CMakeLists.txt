# core: the library. Everything lfview computes, and nothing that draws:
# no GL, no GLFW, no ImGui here (the app links those).
file(GLOB_RECURSE LFVIEW_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lfview_core STATIC ${LFVIEW_CORE_SOURCES})
target_include_directories(lfview_core PUBLIC include PRIVATE src)
target_link_libraries(lfview_core
  PUBLIC TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::STB PkgConfig::SPNG PkgConfig::DEFLATE PkgConfig::JPEG PkgConfig::TIFF Boost::headers
          NLopt::nlopt)
target_compile_options(lfview_core PRIVATE $<$<CONFIG:Release>:-O3>)
