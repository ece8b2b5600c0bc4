# Examples of plumber (filled by its author).
