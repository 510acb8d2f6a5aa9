# Examples, built and run by the tests.
add_executable(controller_loop controller_loop.cpp)
target_link_libraries(controller_loop PRIVATE ocmb_io)
target_compile_options(controller_loop PRIVATE ${OCMB_WARNINGS})
add_test(NAME example_controller_loop COMMAND controller_loop mechanisms/uw_hexapod.yaml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
