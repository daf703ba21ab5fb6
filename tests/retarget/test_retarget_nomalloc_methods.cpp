// The standard (Euler) and B-spline IKs of the retargeting driver for
// test_retarget_nomalloc (see test_retarget_nomalloc_run.cpp), compiled with
// EIGEN_RUNTIME_NO_MALLOC, as every file of the program.
#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>

#include "../qp/test_solvers.hpp"
#include "predik/ik/predictive_ik.hpp"
#include "predik/multibody/kinematic_tree.hpp"
#include "predik/trajectory/trajectory.hpp"

template class predik::PredictiveIK<predik::KinematicTree<double>, predik::Euler<double>,
                                    predik::ActiveSetSolver<double>>;
template class predik::PredictiveIK<predik::KinematicTree<double>, predik::CubicBSpline<5, 8, double>,
                                    predik::ActiveSetSolver<double>>;
