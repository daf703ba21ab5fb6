// libpredik: URDF loading (the non-template functions of predik/multibody/urdf.hpp).
#define PREDIK_DEFINE_COMPILED_FUNCTIONS 1
#include "predik/multibody/urdf.hpp"
