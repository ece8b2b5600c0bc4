# Examples of segmentation (filled by its author).
