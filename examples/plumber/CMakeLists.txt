sma_add_example(plumber_segments plumber_segments.cpp "${SMA_DATA_DIR}/meshes/elephant.off" plumber_elephant.png
  "0.03,0.05,0.07,0.09")
