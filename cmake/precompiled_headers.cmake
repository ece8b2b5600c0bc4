# SMA_PRECOMPILED_HEADERS: CGAL's kernel, Surface_mesh and Eigen's sparse module, which every unit
# of ours includes and which cost about a fifth of a test unit's time, are compiled once into a
# precompiled header that the tests, examples, benchmarks and `sma` reuse. Only these three: a
# larger header (the library's own) takes longer to load than it saves.
add_library(sma_precompiled_headers OBJECT ${CMAKE_CURRENT_LIST_DIR}/precompiled_headers.cpp)
target_link_libraries(sma_precompiled_headers PRIVATE sma_build_settings)
target_precompile_headers(sma_precompiled_headers PRIVATE
  <CGAL/Exact_predicates_inexact_constructions_kernel.h>
  <CGAL/Surface_mesh.h>
  <Eigen/Sparse>)

# sma_use_precompiled_headers(TARGET): TARGET's units start from the shared precompiled header
# (its flags must be those of sma_build_settings; GCC refuses a mismatch, -Winvalid-pch).
function(sma_use_precompiled_headers target)
  target_precompile_headers(${target} REUSE_FROM sma_precompiled_headers)
endfunction()
