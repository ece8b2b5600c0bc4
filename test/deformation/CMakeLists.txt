# Tests of issue 20 (deformation): filled in by its owner.
