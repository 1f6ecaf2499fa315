/* Vectors of CRANE_LANES doubles (GCC/Clang vector extensions): one simulation per lane.
 * The generated crane_mass_forcing_lanes evaluates M, f and 2 Phi of every lane at once;
 * arithmetic is lane-wise, so a lane's result does not depend on what the other lanes hold.
 * Four lanes fill an AVX2 register (and two SSE2 registers on portable builds). */
#ifndef CRANE_LANES_H
#define CRANE_LANES_H
#include <math.h>

#define CRANE_LANES 4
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
