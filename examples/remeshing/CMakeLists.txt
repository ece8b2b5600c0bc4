# Examples of remeshing.h (doc/pages/remeshing.md): CGAL's mushroom, regular r = 3 and adaptive.
sma_add_example(remesh_surface remesh_surface.cpp "${SMA_DATA_DIR}/meshes/mushroom.off" 3 0.002)
