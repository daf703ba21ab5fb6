// The Newmark IK of the retargeting driver, which test_retarget_nomalloc.cpp
// steps (see test_retarget_nomalloc_run.cpp), compiled with
// EIGEN_RUNTIME_NO_MALLOC, as every file of the program.
#define EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>

#include "../qp/test_solvers.hpp"
#include "predik/ik/predictive_ik.hpp"
#include "predik/multibody/kinematic_tree.hpp"
#include "predik/trajectory/trajectory.hpp"

template class predik::PredictiveIK<predik::KinematicTree<double>, predik::NewmarkBeta<double>,
                                    predik::ActiveSetSolver<double>>;
