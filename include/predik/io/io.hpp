#pragma once
/// \file
/// Umbrella header of the I/O layer that needs only Eigen: BVH motion capture
/// (reader, writer, skeleton kinematics). The QP JSON files need nlohmann-json
/// and are included on their own (predik/io/qp_json.hpp).

#include "predik/io/bvh.hpp"
