// Copyright (c) 2026 Surface_mesh_analysis contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// libFuzzer target: IO::read_surface_mesh() on the input bytes as a .off file; every rejection
// must be an Invalid_input, and an accepted mesh must pass the entry checks (fuzz_common.h).

#include "fuzz_common.h"

SMA_FUZZ_READER_TARGET("off")
