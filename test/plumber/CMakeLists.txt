sma_add_test(plumber test_plumber.cpp FAMILY shapes)
