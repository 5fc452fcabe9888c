#pragma once
// The floating-point assumptions every bound in bake/aa rests on, checked where they can be:
//   * IEEE 754 double arithmetic, each operation rounded once to nearest (no excess precision,
//     no reassociation, no reciprocal approximations, NaN and inf honoured);
//   * no contraction of a * b + c into a fused multiply-add (two roundings become one, and the
//     a priori error bounds of the operations no longer describe the code);
//   * libm results within 1 ulp (measured by aa_containment_test, widened by 2 ulps).
// The first is checked by the compiler's own macros here, so that a build with -ffast-math,
// -Ofast, -funsafe-math-optimizations, -fassociative-math, -freciprocal-math,
// -ffinite-math-only or x87 excess precision stops with an error instead of silently losing
// rigour. Contraction has no macro: contraction_detected() tests it at run time in code compiled
// with the library's flags, the build runs it after linking bake_aa (aa_fp_check) and fails on a
// contracting compiler, and bake/aa/CMakeLists.txt refuses the flags at configure time.
#if defined(__FAST_MATH__)
#error "bake/aa: compiled with -ffast-math or -Ofast; the bounds need IEEE arithmetic (remove the flag)"
#endif
#if defined(__ASSOCIATIVE_MATH__)
#error "bake/aa: compiled with -fassociative-math or -funsafe-math-optimizations; the bounds need IEEE arithmetic"
#endif
#if defined(__RECIPROCAL_MATH__)
#error "bake/aa: compiled with -freciprocal-math; the bounds need correctly rounded division"
#endif
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "bake/aa: compiled with -ffinite-math-only; overflow and entire forms need inf and NaN"
#endif
#if defined(__FLT_EVAL_METHOD__) && __FLT_EVAL_METHOD__ != 0
#error "bake/aa: double expressions are evaluated in excess precision (x87?); the bounds need SSE2 doubles"
#endif

namespace aa {

// True if this library's compiled code fuses a * b + c (e.g. built with -ffp-contract=fast on a
// machine with FMA). Operands come through volatile reads, so the compiler cannot fold the test.
bool contraction_detected() noexcept;

}  // namespace aa
