# ocmb optimize's problem and solver (docs/optimize.md), NLopt;
# only the executable needs it (not installed).
add_library(ocmb_design STATIC design_problem.cpp optimize.cpp)
target_include_directories(ocmb_design PUBLIC ${PROJECT_SOURCE_DIR}/src)  # "design/optimize.hpp"
if(TARGET NLopt::nlopt_cxx)
  target_link_libraries(ocmb_design PUBLIC ocmb_core PRIVATE ocmb_common NLopt::nlopt_cxx)
else()
  target_link_libraries(ocmb_design PUBLIC ocmb_core PRIVATE ocmb_common NLopt::nlopt)
endif()
target_compile_options(ocmb_design PRIVATE ${OCMB_WARNINGS})
