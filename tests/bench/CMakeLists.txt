find_package(benchmark REQUIRED)
add_executable(ocmb_bench bench.cpp)
target_link_libraries(ocmb_bench PRIVATE ocmb_core benchmark::benchmark)
target_include_directories(ocmb_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # test_util.hpp's RandomGrasp
