sma_add_test(test_surfaces test_test_surfaces.cpp FAMILY basics)
