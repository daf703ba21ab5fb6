#pragma once
/// \file
/// Umbrella header of the retarget layer (paper Sec. IV-C): target-motion CSV,
/// resampling, the valve demo, gnuplot figures, the retargeting driver, the
/// joint selection, the feasibility report and the weight sweep.
/// Needs nothing beyond the core (the URDF loader is separate:
/// predik/multibody/urdf.hpp).

#include "predik/retarget/driver.hpp"
#include "predik/retarget/feasibility.hpp"
#include "predik/retarget/joint_selection.hpp"
#include "predik/retarget/plots.hpp"
#include "predik/retarget/resample.hpp"
#include "predik/retarget/sweep.hpp"
#include "predik/retarget/target_csv.hpp"
#include "predik/retarget/valve_demo.hpp"
