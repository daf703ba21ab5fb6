// libpredik: the target-motion CSV reader and writer, the gnuplot figures.
#define PREDIK_DEFINE_TARGET_CSV 1
#define PREDIK_DEFINE_PLOTS 1
#include "predik/retarget/plots.hpp"
#include "predik/retarget/target_csv.hpp"
