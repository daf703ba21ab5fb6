#pragma once
/// \file
/// Umbrella header of the QP layer: the problem, settings, statuses and
/// results, the QpSolver concept, input validation and the default solver
/// ActiveSetSolver (needs only Eigen). NloptSlsqpSolver needs NLopt and is
/// included on its own (predik/qp/nlopt_slsqp.hpp, meson dependency
/// 'predik-nlopt').

#include "predik/qp/active_set.hpp"
#include "predik/qp/problem.hpp"
#include "predik/qp/result.hpp"
#include "predik/qp/solver_concept.hpp"
#include "predik/qp/validate.hpp"
