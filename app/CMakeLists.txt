# app: the single binary `lfview` (CLI, viewer, voting, headless).
# Everything but main.cpp goes into lfview_app, which the tests link too.
file(GLOB_RECURSE LFVIEW_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM LFVIEW_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(lfview_app STATIC ${LFVIEW_APP_SOURCES})
target_include_directories(lfview_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# GL is never linked: the window path gets it from GLFW (which opens libGL),
# the headless path dlopens libOSMesa.so.8 (app/gl/osmesa_context.cpp).
# imgui_gl3_backend comes before libimgui.a so its OpenGL3 backend, which
# loads GL through our pointers, is the one linked.
# Each target names what it uses itself: the app uses TBB directly (the
# render worker's task groups), not only through core.
target_link_libraries(lfview_app PUBLIC lfview_core imgui_gl3_backend PkgConfig::IMGUI PkgConfig::GLFW
                      CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb Threads::Threads ${CMAKE_DL_LIBS}
                      PRIVATE PkgConfig::STB)  # stb_image_write: the bench's BMP, TGA, JPEG inputs
target_compile_options(lfview_app PRIVATE $<$<CONFIG:Release>:-O2>)

add_executable(lfview main.cpp)
target_link_libraries(lfview PRIVATE lfview_app)
# `lfview --version` prints the version of project() in the top CMakeLists.txt.
target_compile_definitions(lfview PRIVATE LFVIEW_VERSION="${PROJECT_VERSION}")
