# core: the library. Everything lfview computes, and nothing that draws:
# no GL, no GLFW, no ImGui here (the app links those).
file(GLOB_RECURSE LFVIEW_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(lfview_core STATIC ${LFVIEW_CORE_SOURCES})
target_include_directories(lfview_core PUBLIC include PRIVATE src)
# TBB is PUBLIC only because a public header needs it (util/thread_limit.hpp
# returns a tbb::global_control); nlohmann_json: camera, plan and parameter
# table headers take JSON.
target_link_libraries(lfview_core
  PUBLIC TBB::tbb nlohmann_json::nlohmann_json
  PRIVATE pugixml::pugixml PkgConfig::STB PkgConfig::SPNG PkgConfig::DEFLATE PkgConfig::JPEG
          PkgConfig::TIFF PkgConfig::HWY PkgConfig::FFTW Boost::headers NLopt::nlopt)
target_compile_options(lfview_core PRIVATE $<$<CONFIG:Release>:-O3>)
# The dispatched kernels: no fused multiply-add contraction, so a sample's
# float value does not depend on whether it fell in a vector body or a scalar
# remainder (which moves with the output's alignment), nor on the target:
# rendering straight into 8/16 bits then equals quantising the float
# rendering, and every target gives the same floats (the tests compare them).
set_source_files_properties(src/render/render_texture.cpp src/render/all_in_focus.cpp
  src/render/hex/hex_fast.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
