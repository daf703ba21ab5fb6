// ik_static_common.hpp: the static path's IK of NewmarkBeta<double> on the one-task set, slack-eliminated form.
#include "ik_static_common.hpp"

template class predik::PredictiveIK<predik_test::Chain6, predik::NewmarkBeta<double>, predik::DefaultSolver,
                                    predik_test::EliminatedPoseSet>;
