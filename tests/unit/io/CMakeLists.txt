# ocmb diff (the library), and the scan chart's panels and title.
ocmb_catch_test(diff_test io ocmb_io)
ocmb_catch_test(scan_svg_test io ocmb_io)  # the scan runs here: the core's results drawn
