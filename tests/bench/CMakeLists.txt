# Google Benchmark (scripts/bench): speed and memory targets, never in a timed test.
find_package(benchmark REQUIRED)
add_executable(ocmb_bench bench.cpp)
target_link_libraries(ocmb_bench PRIVATE ocmb_core benchmark::benchmark)
target_include_directories(ocmb_bench PRIVATE ${OCMB_TEST_SUPPORT})  # test_util.hpp's RandomGrasp
