# The tests mirror the source: unit/<room>/ (the libraries' rooms, one Catch2
# file per source concept), cli/ (the real executable), checks/ (cross-checks
# against independent references: linear programmes, SCRAM, rendering), golden/
# (approved reports), docs/ (the README and manual), layout/ (the tree itself),
# python/, install/, bench/, fuzz/. Every test carries its folder's label:
# `ctest -L kinematics` runs one room, `ctest -L cli` the command line.
find_package(Catch2 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Python 3 REQUIRED COMPONENTS Interpreter)  # the scripts below (Python_EXECUTABLE)
include(Catch)
# test_main.cpp, and the paths the tests need (support/test_paths.hpp) in one
# generated file: no test source carries the tree's location, so ccache serves
# another clone's objects (CI in a fresh folder).
set(OCMB_TEST_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${OCMB_TEST_TMP})
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp CONTENT
"#include \"test_paths.hpp\"
namespace ocmb::test {
const char* const kSourceDir = \"${PROJECT_SOURCE_DIR}\";
const char* const kExe = \"$<TARGET_FILE:ocmb>\";
const char* const kTestTmp = \"${OCMB_TEST_TMP}\";
const char* const kPython = \"${Python_EXECUTABLE}\";
}  // namespace ocmb::test
")
set(OCMB_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/support)
add_library(ocmb_test_main OBJECT support/test_main.cpp ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp)
target_include_directories(ocmb_test_main PRIVATE ${OCMB_TEST_SUPPORT})
target_link_libraries(ocmb_test_main PUBLIC Catch2::Catch2)

# ocmb_catch_test(NAME LABEL [LIBRARY...]): the Catch2 executable NAME from NAME.cpp
# in the calling folder, each test case one ctest test (catch_discover_tests,
# with --warn NoTests: a name that CMake cuts at a ';' then matches nothing and
# fails instead of passing without running), labelled LABEL.
function(ocmb_catch_test name label)
  add_executable(${name} ${name}.cpp $<TARGET_OBJECTS:ocmb_test_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${ARGN})
  target_include_directories(${name} PRIVATE ${OCMB_TEST_SUPPORT})
  target_compile_options(${name} PRIVATE ${OCMB_WARNINGS})
  catch_discover_tests(${name} EXTRA_ARGS --warn NoTests PROPERTIES LABELS ${label})
endfunction()
# ocmb_script_test(NAME LABEL COMMAND...): a test that runs a script, labelled LABEL.
function(ocmb_script_test name label)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS ${label})
endfunction()

add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(checks)
add_subdirectory(golden)
add_subdirectory(docs)
add_subdirectory(layout)
add_subdirectory(python)
add_subdirectory(bench)

# docs/library.md: an outside project (tests/install, a project of its own) can
# find_package(ocmb), link ocmb::core and ocmb::io, load a file. Not in the
# sanitized build: the outside project is not instrumented, and mixing
# instrumented and plain Eigen code is not what this test is about.
if(NOT OCMB_SANITIZE)
  ocmb_script_test(install_find_package layout
    ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/install_check)
  set_tests_properties(install_find_package PROPERTIES PASS_REGULAR_EXPRESSION "dof 4 redundant 2 cycle dof 4")
endif()
