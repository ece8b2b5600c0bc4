sma_add_test(topology test_topology.cpp)
