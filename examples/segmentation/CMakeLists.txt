sma_add_example(zero_genus_patches zero_genus_patches.cpp "${SMA_DATA_DIR}/meshes/elephant.off")
