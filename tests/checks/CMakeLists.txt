# Cross-checks against independent references (label: checks).
# Capacity against a real linear-programming solver (scipy's linprog, HiGHS) on
# seeded random mechanisms and fault sets.
add_executable(capacity_cases capacity_cases.cpp)
target_link_libraries(capacity_cases PRIVATE ocmb_core nlohmann_json::nlohmann_json)
target_include_directories(capacity_cases PRIVATE ${OCMB_TEST_SUPPORT})
ocmb_script_test(capacity_matches_linear_programmes checks
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/capacity_lp_test.py $<TARGET_FILE:capacity_cases> 320 8)
# The rate-set picture of plot --capacity read back from the SVG against linprog
# from the analyze report's T and J̄ (the mirror platform, four fault sets).
ocmb_script_test(capacity_rate_picture_matches_linear_programmes checks
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/capacity_picture_lp.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR}
  ${OCMB_TEST_TMP})
# ocmb reliability's open-psa export read by Debian's SCRAM: the same probability
# and importance (docs/reliability.md).
ocmb_script_test(reliability_matches_scram checks
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reliability_scram.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR}
  ${OCMB_TEST_TMP}/reliability_scram)
# The models of tests/data/import/ against the YAML mechanisms, when the importer is built.
if(TARGET ocmb_import)
  ocmb_script_test(import_models_match_the_yaml_mechanisms checks
    ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/import_models.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR}
    ${OCMB_TEST_TMP}/import_models)
endif()
# Every shipped mechanism file validates against the JSON Schema of the format.
ocmb_script_test(schema_validates_mechanisms checks
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validate_schema.py
  ${PROJECT_SOURCE_DIR}/schema/ocmb-mechanism.schema.json ${PROJECT_SOURCE_DIR})
# ocmb report: one self-contained HTML page, rendered by headless Chromium
# (Debian chromium, installed by scripts/setup --tests) to a screenshot that is
# not blank and a DOM that holds the verdict.
ocmb_script_test(html_report_renders_in_chromium checks
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/html_report_check.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR}
  ${OCMB_TEST_TMP}/html_report)
