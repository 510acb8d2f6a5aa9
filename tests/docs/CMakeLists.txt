# The manual's own tests (docs/, the man page, shell completion, CHANGELOG.md).
# The samples of every page and the citations of pages are checked by
# readme_samples_are_current and readme_sections_cited_exist (tests/CMakeLists.txt).
set(OCMB_DOCS_TMP ${OCMB_TEST_TMP}/docs_tests)

# Every key of the mechanism schema has an entry in docs/file-format.md, and every entry is a key.
add_test(NAME file_reference_covers_schema
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/schema_coverage.py ${PROJECT_SOURCE_DIR})

# scripts/docs (mkdocs --strict, offline) and the site in headless Chromium over 127.0.0.1;
# it runs no ocmb code, so not again in the sanitized build.
if(NOT OCMB_SANITIZE)
  add_test(NAME manual_site_builds_and_renders
    COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/site_check.py ${PROJECT_SOURCE_DIR} ${OCMB_DOCS_TMP}/site)
endif()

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

# CHANGELOG.md's form, and its newest release is what ocmb --version prints.
add_test(NAME changelog_matches_version
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/changelog_check.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR})
