# Render layer: off-screen frames, stick diagrams, PNG I/O, frame writer; and
# the plot script scripts/plots.py on a synthetic run directory.
fivelink_add_test(render_tests
  SOURCES offscreen_renderer_test.cc stick_diagram_test.cc png_frames_test.cc
  LIBS fivelink_render)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME render_plots_py
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plots_test.py
                   ${CMAKE_SOURCE_DIR}/scripts/plots.py)
  set_tests_properties(render_plots_py PROPERTIES TIMEOUT 120)
endif()
