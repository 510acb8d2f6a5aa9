# The real executable on the shipped files (label: cli).
foreach(t cli_test invalid_input_test scan_cli_test report_cli_test optimize_cli_test edges_cli_test
        reliability_cli_test plot_test draw_test map_test certify_cli_test)
  ocmb_catch_test(${t} cli nlohmann_json::nlohmann_json)
  add_dependencies(${t} ocmb)
endforeach()
target_link_libraries(report_cli_test PRIVATE Eigen3::Eigen)
target_link_libraries(optimize_cli_test PRIVATE Eigen3::Eigen)
target_link_libraries(edges_cli_test PRIVATE Eigen3::Eigen)
# The importer (docs/import.md), when it is built: its bad models.
if(TARGET ocmb_import)
  ocmb_catch_test(import_cli_test cli nlohmann_json::nlohmann_json)
  add_dependencies(import_cli_test ocmb)
endif()
# Ctrl-C during a scan: exit 130, the sets so far marked partial, merge refuses them (docs/scan.md).
ocmb_script_test(scan_interrupt_writes_partial_results cli
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scan_interrupt.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR}
  ${OCMB_TEST_TMP}/scan_interrupt)
# ocmb scan --plot and reliability --plot write SVGs that parse and render.
set(svg_check ${PROJECT_SOURCE_DIR}/tests/checks/svg_check.py)
ocmb_script_test(scan_plot_renders cli sh -c "'$<TARGET_FILE:ocmb>' scan '${PROJECT_SOURCE_DIR}/mechanisms/uw_hexapod.yaml' --kinds stuck --only '*-actuator' --max-faults 5 --plot '${OCMB_TEST_TMP}/scan.svg' > /dev/null && ${Python_EXECUTABLE} '${svg_check}' '${OCMB_TEST_TMP}/scan.svg'")
ocmb_script_test(reliability_plot_renders cli sh -c "'$<TARGET_FILE:ocmb>' reliability '${PROJECT_SOURCE_DIR}/mechanisms/mirror_octopod.yaml' --plot '${OCMB_TEST_TMP}/reliability.svg' > /dev/null && ${Python_EXECUTABLE} '${svg_check}' '${OCMB_TEST_TMP}/reliability.svg'")
