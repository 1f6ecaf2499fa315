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

#define CRANE_SPLAT(x) ((crane_vd){0} + (x))

/* sin and cos lane by lane with the C library's scalar functions. */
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
