# The Python module (python/): pytest over this folder, one test per file, on
# the module in the build tree and the real executable; and scripts/python itself
# (label: python).
if(TARGET ocmb_python)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
  if(NOT python_tests)
    message(FATAL_ERROR "no tests in tests/python")
  endif()
  foreach(file ${python_tests})
    get_filename_component(name ${file} NAME_WE)
    # A run that collects no test exits 5: ctest counts it as failed.
    add_test(NAME python.${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=$<TARGET_FILE_DIR:ocmb_python>;OCMB_EXE=$<TARGET_FILE:ocmb>;OCMB_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
  endforeach()
  add_test(NAME python.scripts_python_prints_dof
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/python -c
            "import ocmb; print(ocmb.analyze(ocmb.load('mechanisms/uw_hexapod.yaml'), faults=['strut4-top']).dof)"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.scripts_python_prints_dof PROPERTIES LABELS python
    ENVIRONMENT "OCMB_BUILD_DIR=${PROJECT_BINARY_DIR}" PASS_REGULAR_EXPRESSION "^4\n$")
endif()
