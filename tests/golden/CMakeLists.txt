# Golden reports (label: golden): one test per line of goldens.txt, each running the
# line's command and `ocmb diff` against NAME.json (tests/golden/check), and
# golden_test: every mechanism and scenario has a golden, whose key figures are
# asserted independently.
ocmb_catch_test(golden_test golden ocmb_io)
add_dependencies(golden_test ocmb)
set(goldens ${CMAKE_CURRENT_SOURCE_DIR}/goldens.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${goldens})
file(STRINGS ${goldens} golden_lines REGEX "^[A-Za-z0-9_]")
foreach(line ${golden_lines})
  string(REGEX MATCH "^[^ \t]+" name "${line}")
  add_test(NAME golden.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(golden.${name} PROPERTIES ENVIRONMENT "OCMB_EXE=$<TARGET_FILE:ocmb>" LABELS golden)
endforeach()
