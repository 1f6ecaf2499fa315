/* One step of the classical 4th-order Runge-Kutta method with an embedded 3rd-order error
 * estimate from its first-same-as-last stage, and cubic Hermite dense output. Generic: the
 * right-hand side is a function pointer.
 *
 * Why this method (docs/model.md, section 7): the step is limited by stability on lightly damped
 * 30-43 Hz modes, not by accuracy. RK4 is stable on the imaginary axis up to h|lambda| = 2.83
 * with 4 evaluations per step; Dormand-Prince 5(4) needs 6 and, at damping ratio 0.12, reaches
 * 2.79 (0.74 against 0.47 per evaluation). */
#ifndef RK4_H
#define RK4_H

#define RK_MAX_N 64
#define RK_LAST 4 /* the stage at the step's end: its derivative is the next step's k[0] */

typedef int (*rhs_fn)(void *ctx, double t, const double *y, double *dy);

/* The linear part L = lam P that a step integrates exactly (exponential Runge-Kutta): one real
 * mode relaxing at rate lam < 0, P x = dir (left . x) with left . dir = 1 (its right and left
 * eigenvectors: P is the mode's spectral projector). lam = 0: none, and the step is classical
 * RK4 bit for bit. */
typedef struct {
    double lam;
    double dir[RK_MAX_N];
    double left[RK_MAX_N];
    /* coefficients for the step size h they were set for (rk4_set_step) */
    double z, a1, e2m1, qc, e1m1, g1, g2, g3;
} ExactPart;

typedef struct {
    int n;
    double k[RK_LAST + 1][RK_MAX_N]; /* k[0] = f(t, y); k[1..3] stages; k[4] = f(t + h, y_new) */
    double y_new[RK_MAX_N];
    ExactPart x;
    double ya[RK_MAX_N];     /* the first stage's state (the exponential third stage uses it) */
    double yj[RK_LAST + 1];  /* left . (each stage's state - the step's start) */
} StepWork;

/* Sets the step's linear part (none where lam is not negative or anything is not finite). */
void rk4_set_exact_part(StepWork *w, double lam, const double *dir, const double *left);

/* No linear part: classical RK4. */
void rk4_clear_exact_part(StepWork *w);

/* The linear part's coefficients for a step of size h (before its first stage). */
void rk4_set_step(StepWork *w, double h);

/* The state at which stage s (1..RK_LAST) of a step of size h from y is evaluated, into ys: the
 * derivative there goes to w->k[s]. Stage RK_LAST is the new state (also written to w->y_new). */
void rk4_stage_state(StepWork *w, const double *y, double h, int s, double *ys);

/* The time of stage s (1..RK_LAST) of a step of size h from t. */
double rk4_stage_time(double t, double h, int s);

/* The scaled RMS error estimate of the step, once k[0..RK_LAST] and y_new are set. */
double rk4_error(const StepWork *w, const double *y, double h, double rtol, const double *atol);

/* Dense output of component i at theta in [0, 1] of the step from y_old of size h (cubic
 * Hermite on the step's ends and their derivatives k[0], k[RK_LAST]). */
double rk4_dense_component(const StepWork *w, const double *y_old, double h, int i,
                           double theta);

/* Dense output of every component at theta. */
void rk4_dense(const StepWork *w, const double *y_old, double h, double theta, double *y);
#endif
