ocmb_catch_test(controller_test control ocmb_core)
# The tracking's core math, with the command line's --path grammar (src/cli/track_args.cpp).
ocmb_catch_test(track_test control ocmb_io ocmb_common)
target_sources(track_test PRIVATE ${PROJECT_SOURCE_DIR}/src/cli/track_args.cpp)
target_include_directories(track_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
