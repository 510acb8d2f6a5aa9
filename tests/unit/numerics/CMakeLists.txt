ocmb_catch_test(linalg_test numerics ocmb_core)
ocmb_catch_test(small_qr_test numerics ocmb_core)
target_include_directories(small_qr_test PRIVATE ${PROJECT_SOURCE_DIR}/src)  # "core/numerics/small_qr.hpp"
