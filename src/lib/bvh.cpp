// libpredik: the BVH reader and writer, the human-to-robot map and its targets.
#define PREDIK_DEFINE_BVH 1
#define PREDIK_DEFINE_BVH_MAP 1
#include "predik/io/bvh.hpp"
#include "predik/retarget/bvh_map.hpp"
