/* Vectors of CRANE_LANES doubles (GCC/Clang vector extensions): one simulation per lane.
 * The generated crane_mass_forcing_lanes evaluates M, f and 2 Phi of every lane at once;
 * arithmetic is lane-wise, so a lane's result does not depend on what the other lanes hold.
 * As many lanes as one vector register holds: four with AVX (the local build, -march=native,
 * and the image's x86-64-v3 build), two on the portable x86-64 build (SSE2). Four lanes on SSE2
 * take two registers per operation and made a single simulation 2.4 x slower (127 against
 * 53 ms); two lanes there: 62 ms (docs/model.md 7). */
#ifndef CRANE_LANES_H
#define CRANE_LANES_H
#include <math.h>

#ifndef CRANE_LANES
#if defined(__AVX__)
#define CRANE_LANES 4
#else
#define CRANE_LANES 2
#endif
#endif
typedef double crane_vd __attribute__((vector_size(8 * CRANE_LANES)));
typedef long long crane_vl __attribute__((vector_size(8 * CRANE_LANES))); /* lane masks */

#define CRANE_SPLAT(x) ((crane_vd){0} + (x))

/* Square roots of every lane in one instruction where the register holds the lanes (correctly
 * rounded, as sqrt is: the same numbers as lane by lane). */
#if CRANE_LANES == 4 && defined(__AVX__)
#include <immintrin.h>
static inline crane_vd crane_vsqrt(crane_vd x) { return (crane_vd)_mm256_sqrt_pd((__m256d)x); }
#elif CRANE_LANES == 2 && defined(__SSE2__)
#include <immintrin.h>
static inline crane_vd crane_vsqrt(crane_vd x) { return (crane_vd)_mm_sqrt_pd((__m128d)x); }
#else
static inline crane_vd crane_vsqrt(crane_vd x)
{
    crane_vd r;
    for (int l = 0; l < CRANE_LANES; l++) r[l] = sqrt(x[l]);
    return r;
}
#endif

/* sin and cos of every lane in one call to glibc's vector math library (libmvec: the
 * _ZGV<isa>N<lanes>v_ functions the compiler itself calls for vectorised loops; at most 4 ulp
 * from the correctly rounded value, as the scalar functions are within 1). Lane-wise like the
 * rest, so a lane's result does not depend on the other lanes. Measured: 14 calls per
 * evaluation of M and f, lane by lane 9.5 % of a ground-range query's time; vectorised, 8-9 %
 * less time per simulation on AVX2, 2 % on the portable build (docs/model.md 7).
 * CRANE_SCALAR_TRIG, or a C library without libmvec, keeps the scalar functions. */
#if defined(__GLIBC__) && defined(__x86_64__) && !defined(CRANE_SCALAR_TRIG) && \
    ((CRANE_LANES == 4 && defined(__AVX__)) || (CRANE_LANES == 2 && defined(__SSE2__)))
#include <immintrin.h>
#if CRANE_LANES == 4 && defined(__AVX2__)
__m256d _ZGVdN4v_sin(__m256d x);
__m256d _ZGVdN4v_cos(__m256d x);
static inline crane_vd crane_vsin(crane_vd x) { return (crane_vd)_ZGVdN4v_sin((__m256d)x); }
static inline crane_vd crane_vcos(crane_vd x) { return (crane_vd)_ZGVdN4v_cos((__m256d)x); }
#elif CRANE_LANES == 4
__m256d _ZGVcN4v_sin(__m256d x);
__m256d _ZGVcN4v_cos(__m256d x);
static inline crane_vd crane_vsin(crane_vd x) { return (crane_vd)_ZGVcN4v_sin((__m256d)x); }
static inline crane_vd crane_vcos(crane_vd x) { return (crane_vd)_ZGVcN4v_cos((__m256d)x); }
#else
__m128d _ZGVbN2v_sin(__m128d x);
__m128d _ZGVbN2v_cos(__m128d x);
static inline crane_vd crane_vsin(crane_vd x) { return (crane_vd)_ZGVbN2v_sin((__m128d)x); }
static inline crane_vd crane_vcos(crane_vd x) { return (crane_vd)_ZGVbN2v_cos((__m128d)x); }
#endif
#else
static inline crane_vd crane_vsin(crane_vd x)
{
    crane_vd r;
    for (int l = 0; l < CRANE_LANES; l++) r[l] = sin(x[l]);
    return r;
}

static inline crane_vd crane_vcos(crane_vd x)
{
    crane_vd r;
    for (int l = 0; l < CRANE_LANES; l++) r[l] = cos(x[l]);
    return r;
}
#endif
#endif
