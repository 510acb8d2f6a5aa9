foreach(t scan_test reliability_test)
  ocmb_catch_test(${t} faults ocmb_core)
endforeach()
