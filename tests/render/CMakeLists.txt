# Render layer: off-screen frames, stick diagrams, PNG I/O, frame writer,
# snapshot replays of a Plant; and the plot script scripts/plots.py on real
# runs of the fivelink binary.
fivelink_add_test(render_tests
  SOURCES offscreen_renderer_test.cc stick_diagram_test.cc png_frames_test.cc run_renders_test.cc
          snapshot_renders_test.cc shared_texture_render_test.cc
  LIBS fivelink_render mujoco::mujoco)

# Debian's python3 carries python3-matplotlib; a python3 earlier on PATH
# (e.g. a pyenv shim) may not.
find_program(FIVELINK_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FIVELINK_PYTHON3 python3)
if(FIVELINK_PYTHON3)
  # Real runs: the fivelink binary writes a short walking and a short DSP
  # run, plots.py draws them, and every drawn line is compared with the
  # trace.csv column schema.json names for it.
  add_test(NAME render_plots_py
           COMMAND ${FIVELINK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/plots_test.py
                   $<TARGET_FILE:fivelink> ${CMAKE_SOURCE_DIR}/scripts/plots.py)
  set_tests_properties(render_plots_py PROPERTIES TIMEOUT 120)
  # The run video: walk.mp4 (H.264, one frame per rendered frame, real-time
  # length; ffprobe) and the animated-GIF fallback without ffmpeg.
  add_test(NAME render_video_py
           COMMAND ${FIVELINK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/video_test.py
                   $<TARGET_FILE:fivelink> ${CMAKE_SOURCE_DIR}/scripts/video.py)
  set_tests_properties(render_video_py PROPERTIES TIMEOUT 300)
  # The JSON-to-PNG figure scripts (robustness map, Poincaré domain): a PNG
  # through a temporary name, one-line errors naming the file.
  add_test(NAME render_figure_scripts_py
           COMMAND ${FIVELINK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/figure_scripts_test.py ${CMAKE_SOURCE_DIR}/scripts)
  set_tests_properties(render_figure_scripts_py PROPERTIES TIMEOUT 120)
  set_tests_properties(render_plots_py render_video_py render_figure_scripts_py PROPERTIES
                       ENVIRONMENT_MODIFICATION "${FIVELINK_HERMETIC_ENV}")
endif()

# Frames of real runs (rigid, soft, Hunt-Crossley plants stepped by the
# harness) have no near-black patches outside the robot.
fivelink_add_test(render_frame_tests
  SOURCES frame_darkness_test.cc
  LIBS fivelink_render fivelink_harness mujoco::mujoco)
