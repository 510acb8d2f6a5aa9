# A tiny outside project that finds the installed ocmb, links ocmb::core and
# ocmb::io, loads a mechanism file and runs a controller cycle.
cmake_minimum_required(VERSION 3.20)
project(ocmb_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ocmb REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE ocmb::core ocmb::io)
