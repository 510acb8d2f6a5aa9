foreach(t mechanism_test fault_test hexapod_test)
  ocmb_catch_test(${t} model ocmb_core)
endforeach()
