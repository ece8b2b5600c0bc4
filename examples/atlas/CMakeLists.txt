# The graph-based atlas of a mesh sliced into bands (doc/pages/atlas.md).
sma_add_example(patch_atlas patch_atlas.cpp "${SMA_DATA_DIR}/meshes/cow.off" 5)
