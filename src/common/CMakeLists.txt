# Shared internals (header-only): how numbers read in every report and message,
# name matching for "did you mean", text for XML. Included by their path from
# src/ ("common/names.hpp") by the core, io, the command line, design, Python
# and the tests; not installed, not part of the public API.
add_library(ocmb_common INTERFACE)
target_include_directories(ocmb_common INTERFACE ${PROJECT_SOURCE_DIR}/src)
