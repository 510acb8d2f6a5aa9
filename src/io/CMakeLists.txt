# The file formats: three rooms, bottom to top (tests/layout/include_graph.py):
#   load/      mechanism files (YAML, JSON) into a located, immutable Mechanism; fault lists
#   report/    the reports (text, JSON, YAML, CSV), shard merging, ocmb diff
#   pictures/  SVG pictures and the HTML report, each drawn from the core's results
add_library(ocmb_io
  load/file_text.cpp
  load/load_source.cpp
  load/yaml_node.cpp
  load/load.cpp
  load/load_chains.cpp
  load/load_hexapod.cpp
  load/load_reliability.cpp
  load/requested_faults.cpp
  report/mechanism_edit.cpp
  report/report_json.cpp
  report/report_text.cpp
  report/report_yaml.cpp
  report/verdict_text.cpp
  report/scan_report.cpp
  report/scan_shards.cpp
  report/certify_report.cpp
  report/map_report.cpp
  report/reliability_report.cpp
  report/track_report.cpp
  report/diff.cpp
  pictures/ellipse_svg.cpp
  pictures/track_svg.cpp
  pictures/capacity_svg.cpp
  pictures/certify_svg.cpp
  pictures/map_svg.cpp
  pictures/mechanism_svg.cpp
  pictures/reliability_svg.cpp
  pictures/scan_svg.cpp
  report/html_report.cpp)
add_library(ocmb::io ALIAS ocmb_io)
set_target_properties(ocmb_io PROPERTIES EXPORT_NAME io OUTPUT_NAME ocmb_io)
target_include_directories(ocmb_io PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)  # internal headers by their path from src/
target_link_libraries(ocmb_io PUBLIC ocmb_core nlohmann_json::nlohmann_json PRIVATE yaml-cpp $<BUILD_INTERFACE:ocmb_common>)
target_compile_options(ocmb_io PRIVATE ${OCMB_WARNINGS})
# The file readers and writers are off the hot path: -O1 instead of Release's -O3
# compiles them faster (the first run builds them).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(ocmb_io PRIVATE -O1)
endif()
# Compiled in batches of files (a unity build): the shared headers (Eigen,
# nlohmann-json, about 5 s a file) are then compiled once per batch.
set_target_properties(ocmb_io PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
