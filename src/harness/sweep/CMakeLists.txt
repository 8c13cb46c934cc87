# Many runs: the sweep spec, the runner over the grid, journal, lock,
# streamed results, statistics and the merge of partial folders.
fivelink_layer_library(fivelink_harness_sweep LINKS fivelink_harness_run Threads::Threads)
