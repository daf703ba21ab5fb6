// libpredik: the retargeting driver (retarget, compute_metrics, its CSV writers).
#define PREDIK_DEFINE_RETARGET 1
#include "predik/retarget/driver.hpp"
