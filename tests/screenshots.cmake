# Screenshot tests: one CTest per line of screenshots/cases.txt and headless
# back end, screenshot.osmesa.NAME and screenshot.egl.NAME, each running
# `lfview shot OPTIONS --backend B -o build/screenshots/B/NAME.png --reference screenshots/NAME.png`.
# Both back ends compare with the same references and the same tolerance (1
# step per channel, 0.02% of pixels over it, none over 3 steps): on Mesa's
# llvmpipe they draw into the same framebuffer object and give identical
# pictures (docs/headless-backends.md). LIBGL_ALWAYS_SOFTWARE keeps EGL on
# llvmpipe where a GPU is present: the references are llvmpipe's. The shot
# command prints the worst pixel and writes the actual picture and a
# difference image on failure; a missing reference fails (exit 2) and leaves
# the actual one to look at.
file(STRINGS ${PROJECT_SOURCE_DIR}/screenshots/cases.txt LFVIEW_SHOT_CASES REGEX "^[a-z0-9-]+:")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/screenshots/cases.txt)
set(LFVIEW_SHOT_DIR ${CMAKE_BINARY_DIR}/screenshots)
foreach(backend IN ITEMS osmesa egl)
  file(MAKE_DIRECTORY ${LFVIEW_SHOT_DIR}/${backend})
  foreach(line IN LISTS LFVIEW_SHOT_CASES)
    string(REGEX MATCH "^[a-z0-9-]+" name "${line}")
    string(REGEX REPLACE "^[a-z0-9-]+:[ ]*" "" args "${line}")
    string(REPLACE "@SHARED@" "${LFVIEW_SHARED_DIR}" args "${args}")
    separate_arguments(args UNIX_COMMAND "${args}")
    add_test(NAME screenshot.${backend}.${name}
             COMMAND lfview shot ${args} --backend ${backend} -o ${LFVIEW_SHOT_DIR}/${backend}/${name}.png
                     --reference ${PROJECT_SOURCE_DIR}/screenshots/${name}.png)
    set_tests_properties(screenshot.${backend}.${name} PROPERTIES LABELS "screenshot;${backend}"
                         TIMEOUT 120 ENVIRONMENT LIBGL_ALWAYS_SOFTWARE=1)
  endforeach()
endforeach()

# The real window under a virtual X server: opens, renders the demo, changes
# parameters, exits 0.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME viewer.window_smoke
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:lfview> view --size 900x560
                   --do "frames 3; tab ssp; set ps 9; frames 3; tab sspb; set ps 11; set sigma 4; frames 3; tab db; set wsp 1.5; tab lightfield; fullscreen on; frames 3; fullscreen off; frames 3; quit")
  set_tests_properties(viewer.window_smoke PROPERTIES LABELS window TIMEOUT 120)
else()
  message(WARNING "xvfb-run not found: the windowed viewer smoke test is skipped (apt-get install xvfb xauth)")
endif()
