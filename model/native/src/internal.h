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
    double *m_out; /* optional: M there (lower triangle, row-major, CRANE_NQ^2) */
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

/* The luffing drive's fast overdamped mode (fastmode.c): the real eigenvalue lam < 0 and
 * shape x of lam^2 M + lam C + K over the free coordinates, tracked along a simulation: the
 * structure's part of K and C from the simulation's start, the drives' part and M where it
 * was last refreshed. */
typedef struct {
    int active; /* 0: no such mode (classical RK4) */
    int constrained[CRANE_NQ];
    double K[CRANE_NQ * CRANE_NQ], C[CRANE_NQ * CRANE_NQ]; /* the structure's, symmetric */
    double k_drive[CRANE_NQ], c_drive[CRANE_NQ];             /* the drives' (diagonal) */
    double x[CRANE_NQ];
    double lam;
    int since; /* accepted steps since the last refresh */
} FastMode;

/* Starts tracking at the simulation's initial state (t, y) (fm->active says whether a fast
 * real mode was found); none where the load touches the ground or the boom telescopes, whose
 * stiffness the start would not follow. */
void crane_fast_mode_start(FastMode *fm, int coordinate, double t, const double *y,
                           const double *p, const Drive *drives, const LoadContact *contact,
                           double min_rate);

/* One inverse-iteration step at the state (t, y) with M (lower triangle, as generated) there;
 * clears fm->active if the mode is lost (no real fast root, a singular matrix). */
void crane_fast_mode_refresh(FastMode *fm, double t, const double *y, const Drive *drives,
                             const double *m_lower);

/* The mode's spectral projector at the state (t, y) with M there: dir = (x, lam x, its energy
 * rows), left = ((lam M + C) x, M x, 0) / (2 lam x.Mx + x.Cx), left . dir = 1. */
void crane_fast_mode_projector(const FastMode *fm, double t, const double *y,
                               const Drive *drives, const double *m_lower, double *dir,
                               double *left);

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
