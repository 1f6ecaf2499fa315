/* Shared between the simulator's C files (not part of the Python interface). */
#ifndef CRANE_INTERNAL_H
#define CRANE_INTERNAL_H
#include "crane_model.h"
#include "rk4.h"
#include "simulator.h"

#define CRANE_NP 60 /* runtime parameters, in the order of generated/layout.json */
#define CRANE_MF_SIZE (CRANE_NQ * CRANE_NQ + CRANE_NQ + 1) /* M (lower), f, 2 Phi */
#define CRANE_CT_INDEX 3 /* c_t0..c_t3 follow g_x2, g_y2, g_z2 in the layout */

/* One lane's evaluation of the right-hand side: inputs, where dy (CRANE_NY) and extra
 * (optional, 4 values: kinetic energy J, rope force N, load contact force N, unused) go, and
 * its status (0 ok). y = NULL: an idle lane. */
typedef struct {
    double t;
    const double *y;
    const double *p;
    const Drive *drives;
    const LoadContact *contact;
    double *dy;
    double *extra;
    int status;
} RhsLane;

/* The lanes' inputs as vectors (structure of arrays) and M, f, 2 Phi of the last evaluation.
 * Idle lanes keep the last values written (finite numbers whose results are unused). */
typedef struct {
    crane_vd q[CRANE_NQ], u[CRANE_NQ], p[CRANE_NP], mf[CRANE_MF_SIZE];
} LaneBuffers;

/* Every lane's parameters and state set to p and y (no lane left undefined). */
void crane_lane_buffers_fill(LaneBuffers *buf, const double *y, const double *p);

/* The parameters of one lane (when it takes a new simulation). */
void crane_lane_parameters(LaneBuffers *buf, int lane, const double *p);

/* The right-hand side of every lane with y != NULL, in one evaluation of the generated code. */
void crane_rhs_lanes(RhsLane *lanes, LaneBuffers *buf);

/* Generalized force of a servo drive (before the rope's unilateral clip), N or N m. */
double crane_servo_force(const Drive *d, double t, double q, double u);

/* Monitors one state (an accepted step's end); returns a status. */
int crane_monitor(const SimConfig *cfg, SimResult *res, const double *ct, const Drive *drives,
                  double t, const double *y);

/* Support forces (and the rope) between step ends: the dense-output midpoint of a step. */
int crane_monitor_midpoint(const SimConfig *cfg, SimResult *res, const double *ct,
                           const Drive *drives, const StepWork *w, const double *y_old,
                           double t, double h);

/* One row of samples (layout: model/layout.py, Sample). */
void crane_write_sample(double *row, double t, const double *y, const double *p,
                        const Drive *drives, const LoadContact *contact, const double *ct);

/* Releases engine drives at their target or time limit: 1 if any was, < 0 failure, else 0. */
int crane_release_engines(Drive *drives, double t, const double *y);
#endif
