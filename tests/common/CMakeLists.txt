# The dependency-free helpers of src/common (no MuJoCo, no model).
fivelink_add_test(common_tests SOURCES parallel_for_test.cc file_text_cache_test.cc LIBS fivelink_common)
