#pragma once
/// \file
/// Umbrella header of the I/O layer that needs only Eigen: BVH motion capture
/// (reader, writer, skeleton kinematics) and the QP JSON writer. The QP JSON
/// reader needs nlohmann-json and is included on its own (predik/io/qp_json.hpp).

#include "predik/io/bvh.hpp"
#include "predik/io/qp_json_write.hpp"
