sma_add_test(topology test_topology.cpp FAMILY basics)
sma_add_test(read_polygon_soup test_read_polygon_soup.cpp FAMILY basics)

# `sma info --lenient` reports on files that `sma info` refuses; the small broken files are
# written here, at configure time. (PASS_REGULAR_EXPRESSION replaces the exit-status check: the
# JSON report is printed only on the success path.)
if(TARGET sma)
  set(sma_info_dir "${CMAKE_CURRENT_BINARY_DIR}/info_lenient")
  # A Moebius strip of 4 rungs: manifold, one-sided.
  file(WRITE "${sma_info_dir}/moebius.off" "OFF\n8 8 0\n0.7 0 0\n1.3 0 0\n0 0.788 -0.212\n0 1.212 0.212\n"
    "-1 0 -0.3\n-1 0 0.3\n0 -1.212 -0.212\n0 -0.788 0.212\n"
    "3 0 1 3\n3 0 3 2\n3 2 3 5\n3 2 5 4\n3 4 5 7\n3 4 7 6\n3 6 7 0\n3 6 0 1\n")
  # Three triangles on the edge (0, 1).
  file(WRITE "${sma_info_dir}/book.off" "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 -1 -1\n"
    "3 0 1 2\n3 1 0 3\n3 0 1 4\n")
  # Two triangles that share vertex 0 only.
  file(WRITE "${sma_info_dir}/bowtie.off" "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n"
    "3 0 1 2\n3 0 3 4\n")
  # A PLY face naming vertex 9 of 4 (CGAL's PLY reader passes it on; its OFF reader does not).
  file(WRITE "${sma_info_dir}/out_of_range.ply" "ply\nformat ascii 1.0\nelement vertex 4\n"
    "property float x\nproperty float y\nproperty float z\nelement face 2\n"
    "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n"
    "3 0 1 2\n3 0 1 9\n")

  add_test(NAME cli_info_lenient_moebius COMMAND sma info --lenient "${sma_info_dir}/moebius.off")
  set_tests_properties(cli_info_lenient_moebius PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "\"manifold\": true,.*\"orientable\": false,.*\"non_orientable_components\": {[ \n]*\"count\": 1,")
  add_test(NAME cli_info_lenient_book COMMAND sma info --lenient "${sma_info_dir}/book.off")
  set_tests_properties(cli_info_lenient_book PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "\"manifold\": false,.*\"orientable\": null,.*\"non_manifold_edges\": {[ \n]*\"count\": 1,[ \n]*\"first\": \\[[ \n]*\\[[ \n]*0,[ \n]*1[ \n]*\\]")
  add_test(NAME cli_info_lenient_bowtie COMMAND sma info --lenient "${sma_info_dir}/bowtie.off")
  set_tests_properties(cli_info_lenient_bowtie PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "\"non_manifold_vertices\": {[ \n]*\"count\": 1,[ \n]*\"first\": \\[[ \n]*0[ \n]*\\]")
  add_test(NAME cli_info_lenient_valid COMMAND sma info --lenient "${SMA_DATA_DIR}/meshes/cow.off")
  set_tests_properties(cli_info_lenient_valid PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "\"genus\": 0,.*\"orientable\": true,.*\"problems\": {}")
  add_test(NAME cli_info_lenient_out_of_range COMMAND sma info --lenient "${sma_info_dir}/out_of_range.ply")
  set_tests_properties(cli_info_lenient_out_of_range PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "\"isolated_points\": {[ \n]*\"count\": 1,[ \n]*\"first\": \\[[ \n]*3[ \n]*\\][ \n]*},[ \n]*\"out_of_range_indices\": {[ \n]*\"count\": 1,[ \n]*\"first\": \\[[ \n]*1[ \n]*\\]")
  # Without --lenient, info is unchanged: it refuses the book; a missing file is refused in both.
  add_test(NAME cli_info_strict_book COMMAND sma info "${sma_info_dir}/book.off")
  set_tests_properties(cli_info_strict_book PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "non-manifold edge: the edge \\(0, 1\\) is shared by 3 faces")
  add_test(NAME cli_info_lenient_missing COMMAND sma info --lenient "${sma_info_dir}/missing.off")
  set_tests_properties(cli_info_lenient_missing PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION
    "cannot open '.*missing.off'")
endif()
