// libpredik: PredictiveIK on a KinematicTree<double> with ExplicitNextStep<double> and the active-set solver.
#include "predik/ik/predictive_ik.hpp"

template class predik::PredictiveIK<predik::KinematicTree<double>, predik::ExplicitNextStep<double>,
                                    predik::ActiveSetSolver<double>>;
