#pragma once
/// \file
/// Umbrella header of the spatial layer: constants, `[x]`, `[v x6]`,
/// Transform (Eq. 26-27), SO(3) exp / log.

#include "predik/spatial/constants.hpp"
#include "predik/spatial/rotation.hpp"
#include "predik/spatial/skew.hpp"
#include "predik/spatial/transform.hpp"
