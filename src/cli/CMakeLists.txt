# The executable: one file per subcommand (cmd_<command>.cpp, each RegisterX(CLI::App&)),
# thin: parse the arguments, call the library, print.
add_executable(ocmb
  main.cpp
  commands.cpp
  interrupt.cpp
  progress.cpp
  scan_args.cpp
  track_args.cpp
  cmd_analyze.cpp
  cmd_certify.cpp
  cmd_diff.cpp
  cmd_draw.cpp
  cmd_import.cpp
  cmd_map.cpp
  cmd_merge.cpp
  cmd_optimize.cpp
  cmd_plot.cpp
  cmd_reliability.cpp
  cmd_report.cpp
  cmd_scan.cpp
  cmd_track.cpp
  cmd_validate.cpp
  command_tree.cpp
  cmd_completion.cpp
  cmd_man.cpp)
target_include_directories(ocmb PRIVATE ${PROJECT_SOURCE_DIR}/src)  # "cli/commands.hpp", "common/names.hpp"
target_link_libraries(ocmb PRIVATE ocmb_io ocmb_design ocmb_common CLI11::CLI11)
if(TARGET ocmb_import)
  target_link_libraries(ocmb PRIVATE ocmb_import)
  target_compile_definitions(ocmb PRIVATE OCMB_HAVE_IMPORT)
endif()
target_compile_options(ocmb PRIVATE ${OCMB_WARNINGS})
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(ocmb PRIVATE -O0)  # the command line only parses and dispatches
endif()
set_target_properties(ocmb PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)  # as ocmb_io
