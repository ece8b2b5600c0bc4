// The unit that compiles the precompiled header of cmake/precompiled_headers.cmake; no code.
