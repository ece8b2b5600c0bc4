# Tests of shape_graph (filled by its author).
