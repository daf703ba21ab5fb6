// libpredik: PredictiveIK on a KinematicTree<double> with CubicBSpline<5, 8, double> and the active-set solver.
#include "predik/ik/predictive_ik.hpp"

template class predik::PredictiveIK<predik::KinematicTree<double>, predik::CubicBSpline<5, 8, double>,
                                    predik::ActiveSetSolver<double>>;
