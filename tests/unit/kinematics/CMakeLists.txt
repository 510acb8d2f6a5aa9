foreach(t kinematics_test reciprocal_wrench_test strut_basis_test dense_large_test manipulability_test grasp_test)
  ocmb_catch_test(${t} kinematics ocmb_core)
endforeach()
target_include_directories(strut_basis_test PRIVATE ${PROJECT_SOURCE_DIR}/src)  # "core/kinematics/strut_basis.hpp"
