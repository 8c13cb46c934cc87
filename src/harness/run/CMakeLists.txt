# One run: the resolved set-up, the plant, the controller factory, the
# session loop and the runner that writes its outputs and renders.
fivelink_layer_library(fivelink_harness_run
  LINKS fivelink_harness_output fivelink_harness_disturbance_all fivelink_render)
target_compile_definitions(fivelink_harness_run PUBLIC FIVELINK_HAVE_RENDER=1)
