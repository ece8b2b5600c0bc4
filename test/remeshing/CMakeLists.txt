# Tests of issue 20 (remeshing): filled in by its owner.
