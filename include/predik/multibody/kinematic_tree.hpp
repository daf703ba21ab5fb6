#pragma once
/// \file
/// Runtime kinematic tree (robots known only at run time, e.g. loaded from
/// URDF), in three parts: the Model and its builder
/// (kinematic_tree_model.hpp), its Data (kinematic_tree_data.hpp) and the
/// algorithms (kinematic_tree_algorithms.hpp).

#include "predik/multibody/kinematic_tree_algorithms.hpp"
#include "predik/multibody/kinematic_tree_data.hpp"
#include "predik/multibody/kinematic_tree_model.hpp"
