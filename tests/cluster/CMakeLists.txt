# Scale-out with real schedulers: GNU parallel (always; scripts/bootstrap.sh
# installs it) and a single-node Slurm brought up by scripts/slurm_selftest.sh
# (label "slurm"; needs root, skipped otherwise).
if(TARGET fivelink)
  add_test(NAME cluster_gnu_parallel_shards
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gnu_parallel_shards_test.sh
                   $<TARGET_FILE:fivelink> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cluster_gnu_parallel_shards PROPERTIES LABELS cluster TIMEOUT 300)
endif()
