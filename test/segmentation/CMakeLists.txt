# Tests of segmentation (filled by its author).
