/* Drive laws: the reference profiles (trapezoidal speed with linear ramps, an engine's brake)
 * and the generalized force of a compliant servo or an engine drive. SI units. */
#include <math.h>
#include "internal.h"

/* Reference of an engine drive (its servo phases): the start before the release, then the
 * brake's reference, from where the force was continuous to rest within t_dec. */
static inline void engine_reference(const Drive *d, double t, double *r, double *rd, double *rdd)
{
    *r = d->start;
    *rd = 0.0;
    *rdd = 0.0;
    if (!d->released) return;
    double s = t - d->t_release, v = d->v_release, tb = d->t_dec;
    if (s < 0.0) s = 0.0;
    if (s < tb) {
        *r = d->r_release + v * s - 0.5 * v / tb * s * s;
        *rd = v * (1.0 - s / tb);
        *rdd = -v / tb;
    } else {
        *r = d->r_release + 0.5 * v * tb;
    }
}

void crane_profile(const Drive *d, double t, double *r, double *rd, double *rdd)
{
    if (d->engine) {
        engine_reference(d, t, r, rd, rdd);
        return;
    }
    if (d->travel == 0.0) { /* a drive that holds its position: the common case */
        *r = d->start;
        *rd = 0.0;
        *rdd = 0.0;
        return;
    }
    double tau = t - d->t0, dist = fabs(d->travel), sgn = d->travel < 0 ? -1.0 : 1.0;
    double pos = 0.0, vel = 0.0, acc = 0.0;
    if (dist > 0.0 && d->v_max > 0.0 && tau > 0.0) {
        double a1 = d->v_max / d->t_acc, a2 = d->v_max / d->t_dec;
        double vp = d->v_max;
        double ramps = vp * vp / (2 * a1) + vp * vp / (2 * a2);
        if (ramps > dist) vp = sqrt(2.0 * dist / (1.0 / a1 + 1.0 / a2));
        double t1 = vp / a1, t3 = vp / a2;
        double d1 = 0.5 * a1 * t1 * t1, d3 = 0.5 * a2 * t3 * t3;
        double tc = (dist - d1 - d3) / vp;
        if (tc < 0) tc = 0;
        if (tau < t1) {
            acc = a1; vel = a1 * tau; pos = 0.5 * a1 * tau * tau;
        } else if (tau < t1 + tc) {
            vel = vp; pos = d1 + vp * (tau - t1);
        } else if (tau < t1 + tc + t3) {
            double s = tau - t1 - tc;
            acc = -a2; vel = vp - a2 * s; pos = d1 + vp * tc + vp * s - 0.5 * a2 * s * s;
        } else {
            pos = dist;
        }
    }
    *r = d->start + sgn * pos;
    *rd = sgn * vel;
    *rdd = sgn * acc;
}

/* Generalized force of a servo drive (before the rope's unilateral clip): the compliant servo
 * law, or an engine drive's characteristic minus its friction between start and release. */
double crane_servo_force(const Drive *d, double t, double q, double u)
{
    if (d->engine && !d->released && t >= d->t0) {
        double sgn = d->travel < 0 ? -1.0 : 1.0;
        double lam = d->t_startup > 0.0 ? fmin(1.0, (t - d->t0) / d->t_startup) : 1.0;
        return d->base + sgn * lam * d->stall - d->stall / d->no_load_speed * u -
               d->friction * tanh(u / d->friction_speed);
    }
    double r, rd, rdd;
    crane_profile(d, t, &r, &rd, &rdd);
    double k = d->stiffness;
    if (d->rope) k = d->stiffness / (d->rope_falls * q + d->rope_extra_m);
    return d->hold + k * (r - q) + d->damping * (rd - u);
}
