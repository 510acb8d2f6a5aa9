# The tree itself (label: layout).
# The rooms include one way (numerics < model < … < control; io: load < report <
# pictures) and the public headers include only public headers, without cycles.
ocmb_script_test(include_order_is_one_way layout
  ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/include_graph.py ${PROJECT_SOURCE_DIR})
# The libraries alone configure without CLI11, NLopt, Catch2 or Google Benchmark.
ocmb_script_test(library_only_build_configures layout
  ${CMAKE_CURRENT_SOURCE_DIR}/library_only.sh ${PROJECT_SOURCE_DIR} ${OCMB_TEST_TMP}/library_only)
set_tests_properties(library_only_build_configures PROPERTIES PASS_REGULAR_EXPRESSION "library-only build configured")
