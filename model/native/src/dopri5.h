/* One Dormand-Prince 5(4) step with its error estimate and dense output (Hairer, Norsett and
 * Wanner, Solving ODEs I, dopri5). Generic: the right-hand side is a function pointer. */
#ifndef DOPRI5_H
#define DOPRI5_H

#define DOPRI_MAX_N 64

typedef int (*rhs_fn)(void *ctx, double t, const double *y, double *dy);

typedef struct {
    int n;
    double k[7][DOPRI_MAX_N];
    double y_new[DOPRI_MAX_N];
    double cont[5][DOPRI_MAX_N];
} DopriWork;

/* The state at which stage s (1..6) of a step of size h from y is evaluated, into ys: the
 * derivative there goes to w->k[s]. Stage 6 is the new state (also written to w->y_new),
 * whose derivative k[6] is the next step's k[0] (first same as last). */
void dopri5_stage_state(DopriWork *w, const double *y, double h, int s, double *ys);

/* The time of stage s (1..6) of a step of size h from t. */
double dopri5_stage_time(double t, double h, int s);

/* The scaled RMS error estimate of the step, once k[0..6] and y_new are set. */
double dopri5_error(const DopriWork *w, const double *y, double h, double rtol,
                    const double *atol);

/* Attempt a step of size h from (t, y) with k[0] = f(t, y) already in w->k[0]. On return
 * w->y_new and w->k[6] = f(t + h, y_new) are set and *err is the scaled RMS error.
 * Returns the first non-zero status of the right-hand side, else 0. */
int dopri5_attempt(rhs_fn f, void *ctx, DopriWork *w, double t, const double *y, double h,
                   double rtol, const double *atol, double *err);

/* Prepare dense output after an accepted step from (y_old, h). */
void dopri5_prepare_dense(DopriWork *w, const double *y_old, double h);

/* Dense output of component i alone at theta, straight from the stages (no preparation). */
double dopri5_dense_component(const DopriWork *w, const double *y_old, double h, int i,
                              double theta);

/* Dense output at theta in [0, 1] of the last accepted step. */
void dopri5_dense(const DopriWork *w, double theta, double *y);
#endif
