// libpredik: PredictiveIK on a KinematicTree<double> with NewmarkBeta<double> and the active-set solver.
#include "predik/ik/predictive_ik.hpp"

template class predik::PredictiveIK<predik::KinematicTree<double>, predik::NewmarkBeta<double>,
                                    predik::ActiveSetSolver<double>>;
