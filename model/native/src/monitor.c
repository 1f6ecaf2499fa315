/* What happens at the states the integrator accepts: monitoring of the support forces and the
 * validated range, samples, and the release of engine drives. */
#include <math.h>
#include <string.h>
#include "crane_model.h"
#include "internal.h"

#define NQ CRANE_NQ
#define NY CRANE_NY

void crane_write_sample(double *row, double t, const double *y, const double *p,
                         const Drive *drives, const LoadContact *contact, const double *ct)
{
    double dy[NY], extra[4], en[2];
    crane_rhs(t, y, p, drives, contact, dy, extra);
    crane_energy(y, y + NQ, p, en);
    row[0] = t;
    memcpy(row + 1, y, 2 * NQ * sizeof(double));
    for (int i = 0; i < 4; i++) row[1 + 2 * NQ + i] = ct[i] * y[i];
    double *e = row + 5 + 2 * NQ;
    e[0] = extra[0];
    e[1] = en[0];
    e[2] = en[1];
    e[3] = y[2 * NQ];
    e[4] = y[2 * NQ + 1];
    e[5] = y[2 * NQ + 2];
    e[6] = extra[1];
    e[7] = extra[2];
}

/* Tension of the elastic rope (xi_13 servo), N; 0 when slack or when the rope is rigid. */
static double rope_tension(const Drive *d, double t, const double *y)
{
    if (d->mode != MODE_SERVO || !d->rope) return 0.0;
    double tension = d->hold - crane_servo_force(d, t, y[13], y[NQ + 13]);
    return tension > 0.0 ? tension : 0.0;
}

/* The operator releases an engine drive at its target, or at t_latest (an emergency stop, or
 * STATUS_ENGINE_LATE with late_fails); the brake takes over (engine_reference). Returns 1 if
 * any was released, a status < 0 on failure, else 0. */
int crane_release_engines(Drive *drives, double t, const double *y)
{
    int any = 0;
    for (int j = 0; j < NQ; j++) {
        Drive *d = &drives[j];
        if (d->mode != MODE_SERVO || !d->engine || d->released || t < d->t0) continue;
        double sgn = d->travel < 0 ? -1.0 : 1.0;
        int reached = sgn * (y[j] - d->target) >= 0.0;
        if (!reached && t < d->t_latest) continue;
        if (!reached && d->late_fails) return STATUS_ENGINE_LATE;
        double q = y[j], u = y[NQ + j], force = crane_servo_force(d, t, q, u);
        double k = d->stiffness;
        if (d->rope) k = d->stiffness / (d->rope_falls * q + d->rope_extra_m);
        d->released = reached ? 1 : 2;
        d->t_release = t;
        d->r_release = q + (force - d->hold) / k;
        d->v_release = u;
        any = 1;
    }
    return any;
}

/* Support forces (and the rope) between step ends: the dense-output midpoint of a step. */
int crane_monitor_midpoint(const SimConfig *cfg, SimResult *res, const double *ct,
                           const Drive *drives, const StepWork *w, const double *y_old,
                           double t, double h)
{
    static const int used[] = {0, 1, 2, 3, 11, 13, NQ + 13};
    double ym[NY] = {0};
    for (unsigned k = 0; k < sizeof(used) / sizeof(used[0]); k++)
        ym[used[k]] = rk4_dense_component(w, y_old, h, used[k], 0.5);
    int lifted = -1;
    for (int i = 0; i < 4; i++) {
        double force = ct[i] * ym[i];
        if (!isfinite(force)) return STATUS_NOT_FINITE;
        if (force < res->min_force[i]) {
            res->min_force[i] = force;
            res->t_min_force[i] = t + 0.5 * h;
            res->slew_at_min_force[i] = ym[11];
        }
        if (force > res->max_force[i]) {
            res->max_force[i] = force;
            res->t_max_force[i] = t + 0.5 * h;
        }
        if (force < cfg->force_threshold[i] && lifted < 0) lifted = i;
    }
    double tension = rope_tension(&drives[13], t + 0.5 * h, ym);
    if (tension > res->max_rope_force) res->max_rope_force = tension;
    if (lifted >= 0 && cfg->stop_on_liftoff) {
        res->detail = lifted;
        return STATUS_LIFTOFF;
    }
    return 0;
}

/* Monitors one state (an accepted step end); returns a status. */
int crane_monitor(const SimConfig *cfg, SimResult *res, const double *ct, const Drive *drives,
                  double t, const double *y)
{
    for (int j = 0; j < NY; j++)
        if (!isfinite(y[j])) return STATUS_NOT_FINITE;
    for (int j = 0; j < NQ; j++) {
        if (y[j] < cfg->q_min[j] || y[j] > cfg->q_max[j]) {
            res->detail = j;
            return STATUS_OUT_OF_RANGE;
        }
    }
    int lifted = -1;
    for (int i = 0; i < 4; i++) {
        double force = ct[i] * y[i];
        if (force < res->min_force[i]) {
            res->min_force[i] = force;
            res->t_min_force[i] = t;
            res->slew_at_min_force[i] = y[11];
        }
        if (force > res->max_force[i]) {
            res->max_force[i] = force;
            res->t_max_force[i] = t;
        }
        if (force < cfg->force_threshold[i] && lifted < 0) lifted = i;
    }
    double dv = fabs(y[8] * y[15]), dh = fabs(y[7] * y[15]);
    if (dv > res->max_abs_boom_deflection_v) res->max_abs_boom_deflection_v = dv;
    if (dh > res->max_abs_boom_deflection_h) res->max_abs_boom_deflection_h = dh;
    if (fabs(y[14]) > res->max_abs_bearing) res->max_abs_bearing = fabs(y[14]);
    double tension = rope_tension(&drives[13], t, y);
    if (tension > res->max_rope_force) res->max_rope_force = tension;
    if (lifted >= 0 && cfg->stop_on_liftoff) {
        res->detail = lifted;
        return STATUS_LIFTOFF;
    }
    return 0;
}
