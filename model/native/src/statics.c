/* Static equilibrium: f(xi, 0) = 0 on chosen coordinates by chord Newton (model/statics.py).
 * The Jacobian by central differences, its 2n perturbed states CRANE_LANES at a time; one LU
 * factorisation (partial pivoting) serves until the steps stop shrinking fast. */
#include <math.h>
#include <string.h>
#include "crane_model.h"
#include "internal.h"
#include "simulator.h"

#define NQ CRANE_NQ

typedef struct {
    const double *q0;
    const double *p;
    const int *unknowns;
    int n, luff, bearing;
    double elevation;
} StaticProblem;

/* The state with the unknowns at x (the luffing angle follows the bearing's deflection). */
static void state_at(const StaticProblem *sp, const double *x, double *q)
{
    memcpy(q, sp->q0, NQ * sizeof(double));
    for (int i = 0; i < sp->n; i++) q[sp->unknowns[i]] = x[i];
    if (sp->luff >= 0) q[sp->luff] = sp->elevation + q[sp->bearing];
}

static void residual(const StaticProblem *sp, const double *x, double *r)
{
    const double zero[NQ] = {0.0};
    double q[NQ], mf[CRANE_MF_SIZE];
    state_at(sp, x, q);
    crane_mass_forcing(q, zero, sp->p, mf);
    for (int i = 0; i < sp->n; i++) r[i] = mf[NQ * NQ + sp->unknowns[i]];
}

/* jac[i * n + j] = d r_i / d x_j by central differences of step h. */
static void jacobian(const StaticProblem *sp, const double *x, double h, double *jac)
{
    LaneBuffers buf;
    double xs[NQ], q[NQ];
    const int evaluations = 2 * sp->n;
    for (int l = 0; l < CRANE_LANES; l++) crane_lane_parameters(&buf, l, sp->p);
    for (int i = 0; i < NQ; i++)
        for (int l = 0; l < CRANE_LANES; l++) {
            buf.q[i][l] = sp->q0[i]; /* lanes a last group leaves idle: finite, unused */
            buf.u[i][l] = 0.0;
        }
    for (int first = 0; first < evaluations; first += CRANE_LANES) {
        for (int l = 0; l < CRANE_LANES && first + l < evaluations; l++) {
            int e = first + l, j = e / 2;
            memcpy(xs, x, sp->n * sizeof(double));
            xs[j] = e % 2 == 0 ? x[j] + h : x[j] - h;
            state_at(sp, xs, q);
            for (int i = 0; i < NQ; i++) buf.q[i][l] = q[i];
        }
        crane_mass_forcing_lanes(buf.q, buf.u, buf.p, buf.mf);
        for (int l = 0; l + 1 < CRANE_LANES && first + l + 1 < evaluations; l += 2) {
            int j = (first + l) / 2;
            for (int i = 0; i < sp->n; i++) {
                const crane_vd f = buf.mf[NQ * NQ + sp->unknowns[i]];
                jac[i * sp->n + j] = (f[l] - f[l + 1]) / (2.0 * h);
            }
        }
    }
}

/* LU factorisation with partial pivoting in place; returns -1 on a zero pivot. */
static int lu_factor(double *a, int n, int *piv)
{
    for (int k = 0; k < n; k++) {
        int best = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(a[i * n + k]) > fabs(a[best * n + k])) best = i;
        piv[k] = best;
        if (a[best * n + k] == 0.0) return -1;
        if (best != k)
            for (int j = 0; j < n; j++) {
                double t = a[k * n + j];
                a[k * n + j] = a[best * n + j];
                a[best * n + j] = t;
            }
        for (int i = k + 1; i < n; i++) {
            double m = a[i * n + k] / a[k * n + k];
            a[i * n + k] = m;
            for (int j = k + 1; j < n; j++) a[i * n + j] -= m * a[k * n + j];
        }
    }
    return 0;
}

static void lu_solve(const double *a, int n, const int *piv, double *b)
{
    for (int k = 0; k < n; k++) {
        double t = b[k];
        b[k] = b[piv[k]];
        b[piv[k]] = t;
    }
    for (int i = 0; i < n; i++)
        for (int k = 0; k < i; k++) b[i] -= a[i * n + k] * b[k];
    for (int i = n - 1; i >= 0; i--) {
        for (int k = i + 1; k < n; k++) b[i] -= a[i * n + k] * b[k];
        b[i] /= a[i * n + i];
    }
}

int crane_solve_static(const double *q0, const double *p, const int *unknowns, int n, int luff,
                       int bearing, double elevation, double fd_step, int max_iterations,
                       double *q_out)
{
    if (n <= 0 || n > NQ) return STATUS_BAD_INPUT;
    StaticProblem sp = {q0, p, unknowns, n, luff, bearing, elevation};
    double x[NQ] = {0.0}, r[NQ], jac[NQ * NQ];
    int piv[NQ];
    double previous = INFINITY;
    jacobian(&sp, x, fd_step, jac);
    if (lu_factor(jac, n, piv)) return STATIC_SINGULAR;
    for (int it = 0; it < max_iterations; it++) {
        residual(&sp, x, r);
        for (int i = 0; i < n; i++) r[i] = -r[i];
        lu_solve(jac, n, piv, r);
        double size = 0.0, largest = 0.0;
        for (int i = 0; i < n; i++) {
            x[i] += r[i];
            size = fmax(size, fabs(r[i]));
        }
        for (int i = 0; i < n; i++) largest = fmax(largest, fabs(x[i]));
        if (!isfinite(size)) return STATIC_NOT_CONVERGED;
        if (size < 1e-15 + 1e-12 * largest) {
            state_at(&sp, x, q_out);
            return 0;
        }
        if (size > 0.3 * previous) { /* slow: a fresh Jacobian at the current point */
            jacobian(&sp, x, fd_step, jac);
            if (lu_factor(jac, n, piv)) return STATIC_SINGULAR;
        }
        previous = size;
    }
    return STATIC_NOT_CONVERGED;
}
