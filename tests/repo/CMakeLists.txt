# Repository checks (no build needed): MuJoCo stays in src/engine and
# src/render, every include goes down the layer table, the repository stands
# alone, and README.md stays short.
find_program(FIVELINK_REPO_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(FIVELINK_REPO_PYTHON3 python3)
if(FIVELINK_REPO_PYTHON3)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME repo_mujoco_confinement
           COMMAND ${FIVELINK_REPO_PYTHON3} ${dir}/check_mujoco_confinement.py ${CMAKE_SOURCE_DIR})
  add_test(NAME repo_mujoco_confinement_catches_include
           COMMAND ${FIVELINK_REPO_PYTHON3} ${dir}/check_mujoco_confinement_selftest.py
                   ${dir}/check_mujoco_confinement.py)
  add_test(NAME repo_layers
           COMMAND ${FIVELINK_REPO_PYTHON3} ${dir}/check_layers.py ${CMAKE_SOURCE_DIR})
  add_test(NAME repo_layers_catches_an_upward_include
           COMMAND ${FIVELINK_REPO_PYTHON3} ${dir}/check_layers.py --self-test)
  add_test(NAME repo_standalone_hygiene
           COMMAND ${FIVELINK_REPO_PYTHON3} ${dir}/check_repo_hygiene.py ${CMAKE_SOURCE_DIR})
  add_test(NAME repo_readme_short
           COMMAND ${FIVELINK_REPO_PYTHON3} ${dir}/check_readme.py ${CMAKE_SOURCE_DIR})
  add_test(NAME repo_one_parallel_for
           COMMAND ${FIVELINK_REPO_PYTHON3} ${dir}/check_one_parallel_for.py ${CMAKE_SOURCE_DIR})
  add_test(NAME repo_one_parallel_for_catches_a_pool
           COMMAND ${FIVELINK_REPO_PYTHON3} ${dir}/check_one_parallel_for.py --self-test)
  set_tests_properties(repo_mujoco_confinement repo_mujoco_confinement_catches_include
                       repo_standalone_hygiene repo_readme_short repo_one_parallel_for
                       repo_one_parallel_for_catches_a_pool repo_layers repo_layers_catches_an_upward_include
                       PROPERTIES TIMEOUT 60)
endif()
