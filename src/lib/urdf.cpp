// libpredik: URDF loading (the non-template functions of predik/multibody/urdf.hpp).
#define PREDIK_DEFINE_URDF 1
#include "predik/multibody/urdf.hpp"
