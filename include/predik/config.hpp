#pragma once
/// \file
/// Header-only or separately compiled.
///
/// predik is header-only: include a header and everything it needs is
/// instantiated in your translation unit. The common `double` types (URDF
/// loading, `KinematicTree<double>` and its algorithms, `ActiveSetSolver<double>` (and
/// `<double, 13, 6>`, the static path's QP of a 7-joint arm with a 6-D task),
/// `NloptSlsqpSolver<double>`, `PredictiveIK` on a `KinematicTree<double>` with
/// each parameterization and the active-set solver) are also compiled once in
/// the library `libpredik` (`src/lib/`). A program that links it defines
/// `PREDIK_SEPARATE_COMPILATION` (meson's `dependency('predik-lib')` does) in
/// every translation unit: the headers then declare those instantiations
/// `extern template` and declare, instead of define, the non-template
/// functions the library holds (URDF loading, the retargeting driver, the
/// target CSV, BVH, map and QP JSON readers, the plots), so they are not
/// compiled again in each file.
///
/// All translation units of a program must agree on the macro (and, as with
/// Eigen, on flags such as -mavx2 that change code paths): the library is the
/// portable build unless it was compiled with those flags too.

#if defined(PREDIK_SEPARATE_COMPILATION)
#define PREDIK_EXTERN_TEMPLATES 1
/// Non-template functions that the library holds are declared `PREDIK_INLINE`:
/// `inline` definitions for header-only use; with PREDIK_SEPARATE_COMPILATION
/// plain declarations, defined (not inline) by the one library file that sets
/// PREDIK_DEFINE_<PART> for the header (src/lib/*.cpp; e.g. PREDIK_DEFINE_URDF).
#define PREDIK_INLINE
#else
#define PREDIK_EXTERN_TEMPLATES 0
#define PREDIK_INLINE inline
#endif
