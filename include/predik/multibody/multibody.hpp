#pragma once
/// \file
/// Umbrella header of the multibody layer: joints, SerialChain,
/// KinematicTree, their Data and the kinematics algorithms (forward
/// kinematics, frame Jacobians and their time derivatives). Does not include
/// urdf.hpp (which needs urdfdom).

#include "predik/multibody/algorithms.hpp"
#include "predik/multibody/frame_state.hpp"
#include "predik/multibody/joints.hpp"
#include "predik/multibody/kinematic_tree.hpp"
#include "predik/multibody/serial_chain.hpp"
