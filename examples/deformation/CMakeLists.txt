# Skeleton-driven deformation of a cow's leg (doc/pages/deformation.md).
sma_add_example(cow_leg cow_leg.cpp "${SMA_DATA_DIR}/meshes/cow.off" 35)
# The split of the cow's body by nearest boundary and its skeleton tree (doc/pages/deformation.md).
sma_add_example(body_split body_split.cpp "${SMA_DATA_DIR}/meshes/cow.off")
