# Examples of issue 20 (deformation).
