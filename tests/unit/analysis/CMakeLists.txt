foreach(t analysis_test alloc_test scale_test)
  ocmb_catch_test(${t} analysis ocmb_core)
endforeach()
ocmb_catch_test(edge_test analysis ocmb_io)  # ReportTree: no NaN/inf in a report
