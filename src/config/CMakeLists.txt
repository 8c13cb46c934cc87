# The strict configuration reader below every other layer: the one error
# type of input files, the nearest-key suggestion and the TOML reader with
# FILE:LINE messages. Robot files (src/model), posture files (src/gait),
# scenarios, controller options, disturbances, sweeps and maps all read
# through it.
add_library(fivelink_config STATIC config_error.cc key_spec.cc key_suggestion.cc toml_reader.cc toml_writer.cc)
target_include_directories(fivelink_config PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(fivelink_config PUBLIC tomlplusplus::tomlplusplus fmt::fmt)
