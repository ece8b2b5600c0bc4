sma_add_test(duality test_duality.cpp)
sma_add_test(duality_exact test_duality_exact.cpp)
