# libFuzzer targets (docs/development.md): the YAML loader, the JSON loader and the fault
# grammar. Built only with -DOCMB_FUZZ=ON and CMAKE_CXX_COMPILER=clang++;
# scripts/fuzz configures, builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "OCMB_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(OCMB_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
# The ocmb sources the loaders need, compiled once with the fuzzer's coverage
# instrumentation and sanitizers, then linked into each fuzzer.
set(src ${PROJECT_SOURCE_DIR}/src)
add_library(ocmb_fuzz_lib OBJECT
  ${src}/core/error.cpp ${src}/core/numerics/linalg.cpp ${src}/core/numerics/small_svd.cpp ${src}/core/model/mechanism.cpp
  ${src}/core/model/hexapod.cpp ${src}/core/model/fault.cpp ${src}/core/kinematics/kinematics.cpp
  ${src}/io/load/yaml_node.cpp ${src}/io/load/load.cpp ${src}/io/load/load_chains.cpp ${src}/io/load/load_hexapod.cpp
  ${src}/io/load/load_reliability.cpp ${src}/io/load/load_source.cpp ${src}/io/load/file_text.cpp)
target_include_directories(ocmb_fuzz_lib PUBLIC ${PROJECT_SOURCE_DIR}/include PRIVATE ${src})  # "common/names.hpp"
target_link_libraries(ocmb_fuzz_lib PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp ${OCMB_LAPACK_LIBRARY})
target_compile_options(ocmb_fuzz_lib PUBLIC -fsanitize=fuzzer-no-link,address,undefined
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
target_include_directories(ocmb_fuzz_lib PUBLIC ${PROJECT_BINARY_DIR}/include)  # ocmb/version.hpp
target_compile_features(ocmb_fuzz_lib PUBLIC cxx_std_17)

foreach(f fuzz_load_yaml fuzz_load_json fuzz_fault_list)
  add_executable(${f} ${f}.cpp $<TARGET_OBJECTS:ocmb_fuzz_lib>)
  target_link_libraries(${f} PRIVATE ocmb_fuzz_lib)
  target_compile_options(${f} PRIVATE ${OCMB_FUZZ_FLAGS} ${OCMB_WARNINGS})
  target_link_options(${f} PRIVATE ${OCMB_FUZZ_FLAGS})
endforeach()
# Only the fault-grammar fuzzer reads a file of the tree; the library stays path-free (ccache).
target_compile_definitions(fuzz_fault_list PRIVATE OCMB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The importer's fuzzers (SDFormat, MJCF), when it is built (libsdformat-dev,
# libmujoco-dev): its sources instrumented, the libraries as Debian ships them.
if(TARGET ocmb_import)
  add_library(ocmb_fuzz_import OBJECT ${src}/import/import.cpp ${src}/import/chains.cpp ${src}/import/sdf_reader.cpp
              ${src}/import/mjcf_reader.cpp)
  target_include_directories(ocmb_fuzz_import PRIVATE ${src} ${OCMB_MUJOCO_INCLUDE_DIR})
  target_link_libraries(ocmb_fuzz_import PUBLIC ocmb_fuzz_lib sdformat12::sdformat12 ${OCMB_MUJOCO_LIBRARY})
  foreach(f fuzz_import_sdf fuzz_import_mjcf)
    add_executable(${f} ${f}.cpp $<TARGET_OBJECTS:ocmb_fuzz_lib> $<TARGET_OBJECTS:ocmb_fuzz_import>)
    target_link_libraries(${f} PRIVATE ocmb_fuzz_import)
    target_compile_options(${f} PRIVATE ${OCMB_FUZZ_FLAGS} ${OCMB_WARNINGS})
    target_link_options(${f} PRIVATE ${OCMB_FUZZ_FLAGS})
  endforeach()
endif()
