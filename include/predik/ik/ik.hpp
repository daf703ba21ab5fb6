#pragma once
/// \file
/// Umbrella header of the ik layer: tasks, error dynamics, future Jacobians, PredictiveIK.
#include "predik/ik/error_dynamics.hpp"
#include "predik/ik/future_jacobian.hpp"
#include "predik/ik/settings.hpp"
#include "predik/ik/task.hpp"
#include "predik/ik/task_set.hpp"
#include "predik/ik/predictive_ik.hpp"
