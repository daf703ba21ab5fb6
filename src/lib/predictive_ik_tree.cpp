// libpredik: PredictiveIK on a KinematicTree<double> with the active-set solver, for the four
// parameterizations. One file: the four share most of the code they instantiate (the tree's task
// kinematics, the error dynamics, Eigen's products), and together they compile in about 1.2x the time
// of one alone.
#include "predik/ik/predictive_ik.hpp"

namespace predik {
template class PredictiveIK<KinematicTree<double>, Euler<double>, ActiveSetSolver<double>>;
template class PredictiveIK<KinematicTree<double>, ExplicitNextStep<double>, ActiveSetSolver<double>>;
template class PredictiveIK<KinematicTree<double>, NewmarkBeta<double>, ActiveSetSolver<double>>;
template class PredictiveIK<KinematicTree<double>, CubicBSpline<5, 8, double>, ActiveSetSolver<double>>;
}  // namespace predik
