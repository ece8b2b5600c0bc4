sma_add_example(duality_figures duality_figures.cpp "${SMA_DATA_DIR}/meshes/cow.off" .)
