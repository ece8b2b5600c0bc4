sma_add_test(progress test_progress.cpp FAMILY basics)
