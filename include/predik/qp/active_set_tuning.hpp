#pragma once
/// \file
/// Every tolerance and tuning constant of ActiveSetSolver, in one place (see docs/qp.md,
/// "Tolerances and constants"). All are relative; `tol` below is settings().tolerance.

namespace predik::active_set_tuning {

// --- Hessian factor -----------------------------------------------------------------------
/// A Cholesky pivot <= min_pivot * max(1, max H_ii) means H is treated as singular.
inline constexpr double min_pivot = 1e-11;
/// Proximal weight of the PSD path: rho = proximal_rho * max(1, max H_ii).
inline constexpr double proximal_rho = 1e-7;
/// H must be symmetric to symmetry * max(1, |H|_max).
inline constexpr double symmetry = 1e-9;
/// Iterative refinement in the Q R method when max L_ii > ill_conditioned * min L_ii.
inline constexpr double ill_conditioned = 1e3;
/// The positive diagonal entries of H span more than equilibrate_ratio: the problem is solved
/// as D H D with D = diag(H)^{-1/2} (so that min_pivot does not mistake a tiny H_ii for zero).
inline constexpr double equilibrate_ratio = 1e12;

// --- Gram method (positive definite H) ----------------------------------------------------
/// A constraint is dependent on the working set when the Schur complement of its Gram
/// entry, g_pp - |C^{-1} g_Ap|^2, is <= gram_dependent * g_pp (or <= 1000 eps g_pp).
inline constexpr double gram_dependent = 1e-12;

// --- Q R method (proximal path and fallback) --------------------------------------------
/// Dependence in the metric of H: |d_2|^2 <= qr_dependent * |d|^2 (no cancellation there).
inline constexpr double qr_dependent = 1e-20;

// --- both dual methods ----------------------------------------------------------------------
/// Ratio test: entries r_j <= ratio_floor * max(1, |r|_inf) of the dual step are ignored.
inline constexpr double ratio_floor = 1e-12;
/// After a recompute, multipliers below -dual_drop * (1 + |u|_inf) leave the working set.
inline constexpr double dual_drop = 1e-13;

// --- proximal outer loop ----------------------------------------------------------------------
inline constexpr int proximal_max_passes = 400;
/// Stop when rho |dx|_inf <= proximal_stationarity * tol * max(1, |g|_inf) ...
inline constexpr double proximal_stationarity = 0.01;
/// ... and |dx|_inf <= proximal_step * max(1, |x|_inf).
inline constexpr double proximal_step = 1e-6;
/// A step longer than proximal_slow * the previous one counts as "not shrinking"; after
/// proximal_slow_count such steps in a row the step is tested as an unbounded direction.
inline constexpr double proximal_slow = 0.7;
inline constexpr int proximal_slow_count = 3;
/// |x|_inf beyond this is unbounded.
inline constexpr double unbounded_x = 1e15;
/// Recession-direction test: H d, and a^T d against the wrong side, within recession |d|.
inline constexpr double recession = 1e-7;

// --- warm-start guess and verify ------------------------------------------------------------
/// A Schur-complement pivot <= guess_pivot * its diagonal entry: dependent rows, no guess.
inline constexpr double guess_pivot = 1e-12;
/// Stationarity on the free variables must hold to guess_stationarity * tol * scale.
inline constexpr double guess_stationarity = 0.1;
/// Multipliers of the guessed inequalities must have the right sign to guess_sign * (1 + |y|).
inline constexpr double guess_sign = 1e-13;
/// Cold guess: working sets tried at most (the equalities, then each time the sides the last
/// minimizer violates added and the wrong-signed ones dropped) before the dual method takes over.
inline constexpr int cold_guess_rounds = 6;
/// Cold guess with a dense H: working sets after the first (which reuses the factor of H) only up
/// to this many variables, since each factors its H_FF anew.
inline constexpr int cold_guess_dense_n = 16;

// --- kernel lengths ------------------------------------------------------------------------
/// Rows of the Gram factor up to this length are solved in plain loops (the IK's working sets),
/// longer ones vectorized: below it a vectorized segment's set-up costs more than its arithmetic.
inline constexpr int short_row = 16;
/// x = x0 + sum lambda_j H^{-1} n_j in plain axpys up to this n, vectorized beyond.
inline constexpr int short_axpy = 32;

}  // namespace predik::active_set_tuning
