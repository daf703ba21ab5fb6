#pragma once
/// \file
/// Umbrella header of the trajectory layer: parameterizations as linear maps (Eq. 6).
#include "predik/trajectory/linear_map.hpp"
#include "predik/trajectory/euler.hpp"
#include "predik/trajectory/explicit_next_step.hpp"
#include "predik/trajectory/newmark_beta.hpp"
#include "predik/trajectory/cubic_bspline.hpp"
