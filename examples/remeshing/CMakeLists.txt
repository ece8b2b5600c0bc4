# Examples of remeshing.h (doc/pages/remeshing.md): CGAL's mushroom, regular r = 3 and adaptive.
sma_add_example(remesh_surface remesh_surface.cpp "${SMA_DATA_DIR}/meshes/mushroom.off" 3 0.002)
# The charts of an atlas with their borders shared: cow.off, closed and of genus 0.
sma_add_example(remesh_atlas remesh_atlas.cpp "${SMA_DATA_DIR}/meshes/cow.off" 3)
