ocmb_catch_test(design_test design ocmb_design)  # ocmb optimize's problem (src/design, not installed)
