#pragma once
/// \file
/// Everything in predik's core (needs only Eigen). The optional parts
/// that need a library are included on their own:
///   predik/multibody/urdf.hpp   URDF loading (urdfdom; meson dependency 'predik-urdf')
///   predik/qp/nlopt_slsqp.hpp   NLopt SLSQP backend (meson dependency 'predik-nlopt')
///   predik/io/qp_json.hpp       QP JSON files (nlohmann-json)
///   predik/retarget/retarget.hpp  motion retargeting tools (CSV, valve demo, driver, plots)

#include "predik/spatial/spatial.hpp"
#include "predik/cmtm/cmtm.hpp"
#include "predik/multibody/multibody.hpp"
#include "predik/trajectory/trajectory.hpp"
#include "predik/qp/qp.hpp"
#include "predik/ik/ik.hpp"
#include "predik/io/io.hpp"
