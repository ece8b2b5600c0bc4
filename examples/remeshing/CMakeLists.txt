# Examples of issue 20 (remeshing).
