// libpredik: the QP JSON reader (the `predik qp` format).
#define PREDIK_DEFINE_QP_JSON 1
#include "predik/io/qp_json.hpp"
