# The README and the manual (docs/), its pictures, the man page, shell completion
# and CHANGELOG.md (label: docs).
set(OCMB_DOCS_TMP ${OCMB_TEST_TMP}/docs_tests)
# Every sample output in README.md and the manual's pages (docs/*.md) is what the tool prints
# (readme_samples.py; `tests/docs/readme_samples.py build/ocmb . --update` rewrites them for review).
ocmb_script_test(readme_samples_are_current docs
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_samples.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR})
# Every page of the manual (docs/PAGE.md "Heading") and README section a comment or message cites exists.
ocmb_script_test(readme_sections_cited_exist docs
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_sections.py ${PROJECT_SOURCE_DIR})
# The pictures committed in docs/images/ render, and are what docs/make-pictures makes now.
file(GLOB doc_svgs ${PROJECT_SOURCE_DIR}/docs/images/*.svg)
if(doc_svgs)
  ocmb_script_test(svg_docs_render docs ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/checks/svg_check.py ${doc_svgs})
endif()
ocmb_script_test(docs_pictures_current docs
  ${CMAKE_CURRENT_SOURCE_DIR}/docs_pictures_current.sh $<TARGET_FILE:ocmb> ${OCMB_TEST_TMP}/docs)
set_tests_properties(docs_pictures_current PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# Every key of the mechanism schema has an entry in docs/file-format.md, and every entry is a key.
ocmb_script_test(file_reference_covers_schema docs
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/schema_coverage.py ${PROJECT_SOURCE_DIR})
# scripts/docs (mkdocs --strict, offline) and the site in headless Chromium over 127.0.0.1;
# it runs no ocmb code, so not again in the sanitized build.
if(NOT OCMB_SANITIZE)
  ocmb_script_test(manual_site_builds_and_renders docs
    ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/site_check.py ${PROJECT_SOURCE_DIR} ${OCMB_DOCS_TMP}/site)
endif()
# The man page and the completion scripts the build wrote (cmake/manual.cmake).
ocmb_script_test(man_page_renders docs
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/man_check.py $<TARGET_FILE:ocmb> ${PROJECT_BINARY_DIR}/ocmb.1)
ocmb_script_test(shell_completion_offers_every_option docs
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/completion_check.py $<TARGET_FILE:ocmb> ${OCMB_DOCS_TMP}/completion)
set_tests_properties(shell_completion_offers_every_option PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
if(NOT OCMB_SANITIZE)  # as install_find_package: an install of the plain build
  ocmb_script_test(manual_installs docs
    ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${PROJECT_BINARY_DIR} ${OCMB_DOCS_TMP}/install)
endif()
# CHANGELOG.md's form, and its newest release is what ocmb --version prints.
ocmb_script_test(changelog_matches_version docs
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/changelog_check.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR})
