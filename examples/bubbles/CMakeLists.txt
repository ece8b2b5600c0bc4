sma_add_example(bubbles_labels bubbles_labels.cpp "${SMA_DATA_DIR}/meshes/elephant.off" 5 bubbles_elephant_)
