#pragma once
/// \file
/// Compiler hints used by the hot paths: PREDIK_ALWAYS_INLINE, and
/// PREDIK_ALWAYS_INLINE_LAMBDA for a lambda (the inliner's budget is exhausted
/// in the unrolled joint recursion, and small helpers would become calls), and
/// PREDIK_RESTRICT (lets the vectorizer skip its run-time aliasing checks, in
/// the loop of detail::sincos_block).

#if defined(__GNUC__) || defined(__clang__)
#define PREDIK_ALWAYS_INLINE [[gnu::always_inline]] inline
#define PREDIK_ALWAYS_INLINE_LAMBDA __attribute__((always_inline))  ///< after a lambda's parameter list
#define PREDIK_RESTRICT __restrict
#else
#define PREDIK_ALWAYS_INLINE inline
#define PREDIK_ALWAYS_INLINE_LAMBDA
#define PREDIK_RESTRICT
#endif
