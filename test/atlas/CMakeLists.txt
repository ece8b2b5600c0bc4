# Tests of atlas (filled by its author).
