# import: SDFormat and MJCF models (docs/import.md), its own
# library, built when Debian's libsdformat-dev and libmujoco-dev are installed
# (OCMB_IMPORT=AUTO; ON requires them, OFF leaves it out; the root CMakeLists
# finds them). MuJoCo by find_path/find_library: its CMake config wants OpenGL
# and libqhull's headers, which reading a model does not need.
set(OCMB_IMPORT_BUILT OFF CACHE INTERNAL "the importer is built (scripts/setup --import checks it)")
if(NOT OCMB_IMPORT STREQUAL "OFF")
  if(sdformat12_FOUND AND OCMB_MUJOCO_INCLUDE_DIR AND OCMB_MUJOCO_LIBRARY)
    add_library(ocmb_import STATIC import.cpp chains.cpp sdf_reader.cpp mjcf_reader.cpp)
    target_include_directories(ocmb_import PUBLIC ${PROJECT_SOURCE_DIR}/include
                               PRIVATE ${PROJECT_SOURCE_DIR}/src ${OCMB_MUJOCO_INCLUDE_DIR})
    target_link_libraries(ocmb_import PUBLIC ocmb_io PRIVATE sdformat12::sdformat12 ${OCMB_MUJOCO_LIBRARY})
    target_compile_options(ocmb_import PRIVATE ${OCMB_WARNINGS} $<$<CONFIG:Release>:-O1>)  # off the hot path, as ocmb_io
    set(OCMB_IMPORT_BUILT ON CACHE INTERNAL "the importer is built (scripts/setup --import checks it)")
    message(STATUS "SDFormat/MJCF importer: built (libsdformat12, ${OCMB_MUJOCO_LIBRARY})")
  endif()
  if(NOT OCMB_IMPORT_BUILT AND OCMB_IMPORT STREQUAL "ON")
    message(FATAL_ERROR "OCMB_IMPORT=ON needs libsdformat-dev (12) and libmujoco-dev: run scripts/setup --import")
  elseif(NOT OCMB_IMPORT_BUILT)
    message(STATUS "SDFormat/MJCF importer: not built (scripts/setup --import installs libsdformat-dev and libmujoco-dev)")
  endif()
endif()
