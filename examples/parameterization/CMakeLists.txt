sma_add_example(parameterize_patch parameterize_patch.cpp "${SMA_DATA_DIR}/meshes/mushroom.off"
  "${SMA_DATA_DIR}/meshes/mech-holes-shark.off")
sma_add_example(compare_cuts compare_cuts.cpp "${SMA_DATA_DIR}/meshes/mech-holes-shark.off")
sma_add_example(parameterize_surface parameterize_surface.cpp "${SMA_DATA_DIR}/meshes/eight.off"
  "${SMA_DATA_DIR}/meshes/knot2.off" "${SMA_DATA_DIR}/meshes/mech-holes-shark.off")
sma_add_example(family_of_cuts family_of_cuts.cpp "${SMA_DATA_DIR}/meshes/eight.off")
