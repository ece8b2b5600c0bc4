# Examples of atlas (filled by its author).
