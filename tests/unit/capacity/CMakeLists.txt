foreach(t statics_test capacity_test capacity_route_test)
  ocmb_catch_test(${t} capacity ocmb_core)
endforeach()
# The wrench-set slice of plot --capacity against the analysis' load utilization.
ocmb_catch_test(capacity_slice_test capacity ocmb_io)
