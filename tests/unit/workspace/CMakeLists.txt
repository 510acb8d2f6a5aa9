ocmb_catch_test(certify_bound_test workspace ocmb_core)
# The certified boxes against the dense and fast paths at poses inside them.
ocmb_catch_test(certify_test workspace ocmb_io)
