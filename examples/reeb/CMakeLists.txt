sma_add_example(reeb_graph reeb_graph_example.cpp "${SMA_DATA_DIR}/meshes/eight.off" 16)
