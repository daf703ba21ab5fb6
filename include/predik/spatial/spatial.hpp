#pragma once
/// \file
/// Umbrella header of the spatial layer: constants, `[x]`, `[v x6]`,
/// Transform (Eq. 26-27), the SO(3) toolbox (exp, log, angle; so3.hpp).

#include "predik/spatial/constants.hpp"
#include "predik/spatial/rotation.hpp"
#include "predik/spatial/skew.hpp"
#include "predik/spatial/so3.hpp"
#include "predik/spatial/transform.hpp"
