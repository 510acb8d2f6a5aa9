# The README and the pictures it shows (label: docs).
# Every sample output is what the tool prints (readme_samples.py;
# `tests/docs/readme_samples.py build/ocmb . --update` rewrites them for review).
ocmb_script_test(readme_samples_are_current docs
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_samples.py $<TARGET_FILE:ocmb> ${PROJECT_SOURCE_DIR})
# Every README section a comment or message cites is a heading of README.md.
ocmb_script_test(readme_sections_cited_exist docs
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_sections.py ${PROJECT_SOURCE_DIR})
# The pictures committed in docs/ render, and are what docs/make-pictures makes now.
file(GLOB doc_svgs ${PROJECT_SOURCE_DIR}/docs/*.svg)
if(doc_svgs)
  ocmb_script_test(svg_docs_render docs ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/checks/svg_check.py ${doc_svgs})
endif()
ocmb_script_test(docs_pictures_current docs
  ${CMAKE_CURRENT_SOURCE_DIR}/docs_pictures_current.sh $<TARGET_FILE:ocmb> ${OCMB_TEST_TMP}/docs)
set_tests_properties(docs_pictures_current PROPERTIES WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
