# Tests of plumber (filled by its author).
