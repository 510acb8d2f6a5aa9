# The progress line (src/cli/progress.cpp) and a scan on a terminal (script(1)).
ocmb_catch_test(progress_test cli ocmb_common)
target_sources(progress_test PRIVATE ${PROJECT_SOURCE_DIR}/src/cli/progress.cpp)
target_include_directories(progress_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
add_dependencies(progress_test ocmb)
