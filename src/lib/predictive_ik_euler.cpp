// libpredik: PredictiveIK on a KinematicTree<double> with Euler<double> and the active-set solver.
#include "predik/ik/predictive_ik.hpp"

template class predik::PredictiveIK<predik::KinematicTree<double>, predik::Euler<double>,
                                    predik::ActiveSetSolver<double>>;
