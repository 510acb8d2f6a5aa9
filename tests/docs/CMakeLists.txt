# The manual's own tests (the man page, shell completion).
# The samples of every page and the citations of pages are checked by
# readme_samples_are_current and readme_sections_cited_exist (tests/CMakeLists.txt).
set(OCMB_DOCS_TMP ${OCMB_TEST_TMP}/docs_tests)

# The man page and the completion scripts the build wrote (cmake/manual.cmake).
add_test(NAME man_page_renders
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/man_check.py $<TARGET_FILE:ocmb> ${PROJECT_BINARY_DIR}/ocmb.1)
add_test(NAME shell_completion_offers_every_option
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/completion_check.py $<TARGET_FILE:ocmb>
          ${OCMB_DOCS_TMP}/completion
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
if(NOT OCMB_SANITIZE)  # as install_find_package: an install of the plain build
  add_test(NAME manual_installs
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${PROJECT_BINARY_DIR} ${OCMB_DOCS_TMP}/install)
endif()
