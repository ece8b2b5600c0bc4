sma_add_example(render_cow render_cow.cpp "${SMA_DATA_DIR}/meshes/cow.off" cow.png)
# The pictures of doc/images, rendered into the build folder (see the program's header to
# regenerate the committed ones).
sma_add_example(render_doc_images render_doc_images.cpp "${SMA_DATA_DIR}/meshes" .)
