/* The luffing drive's fast overdamped mode, tracked along a simulation for the integrator's
 * exact linear part (rk4.h, ExactPart; docs/model.md, section 7).
 *
 * At drive damping 0.2 the luffing drive's damper, on the small inertia the luff sees with the
 * rest of the crane free (M_jj / (M^-1)_jj is about 115), makes one real mode relax at about
 * -350 1/s; RK4's real-axis bound 2.785 then caps the step at 8 ms, where the chassis modes
 * would allow 11. Its eigenvalue and shape come from the quadratic eigenproblem
 * (lam^2 M + lam C + K) x = 0 of the linearised free coordinates: the structure's K and C
 * (the generated forces: ground, chassis, boom, gravity) by central differences at the
 * simulation's start, where they barely change along it (not where the boom telescopes or the
 * load touches the ground: there no mode is tracked); the drives' stiffness and damping
 * (diagonal: the rope's with its length and slack) and M as the integrator evaluates it,
 * refreshed every few steps with one step of inverse iteration (Ruhe's nonlinear inverse iteration with the
 * Rayleigh functional: the fast root of x.Mx lam^2 + x.Cx lam + x.Kx = 0). With M, C, K
 * symmetric the state-space mode's left eigenvector is ((lam M + C) x, M x), so its spectral
 * projector is exact for the linearisation at that M; the integration is exact for any choice
 * (y' = L y + (f - L y)), a better one only lets the step grow. */
#include <math.h>
#include <string.h>
#include "internal.h"

#define NQ CRANE_NQ
#define LENGTH_COORDINATE 15 /* xi_15, the boom's length (model/layout.py LENGTH) */
#define FD_STEP 1e-7            /* m, rad, m/s, rad/s: central differences of the forces */
#define START_ITERATIONS 30     /* inverse iterations at the start, at most */
#define START_TOLERANCE 1e-12   /* relative change of lam at which the start has converged */
#define PRECHECK_FRACTION 0.7   /* of the rate that pays, below which no mode is sought */

/* Element (i, j) of the lower triangle M as generated (row-major). */
static double m_at(const double *m, int i, int j)
{
    return i >= j ? m[i * NQ + j] : m[j * NQ + i];
}

/* Solves A z = b (n = NQ, A overwritten) by Gaussian elimination with partial pivoting;
 * returns 0, or -1 for a (numerically) singular A. */
static int lu_solve(double *a, double *b)
{
    for (int c = 0; c < NQ; c++) {
        int piv = c;
        for (int r = c + 1; r < NQ; r++)
            if (fabs(a[r * NQ + c]) > fabs(a[piv * NQ + c])) piv = r;
        if (!(fabs(a[piv * NQ + c]) > 0.0)) return -1;
        if (piv != c) {
            for (int k = 0; k < NQ; k++) {
                double t = a[c * NQ + k];
                a[c * NQ + k] = a[piv * NQ + k];
                a[piv * NQ + k] = t;
            }
            double t = b[c];
            b[c] = b[piv];
            b[piv] = t;
        }
        for (int r = c + 1; r < NQ; r++) {
            double f = a[r * NQ + c] / a[c * NQ + c];
            if (f == 0.0) continue;
            for (int k = c; k < NQ; k++) a[r * NQ + k] -= f * a[c * NQ + k];
            b[r] -= f * b[c];
        }
    }
    for (int r = NQ - 1; r >= 0; r--) {
        double s = b[r];
        for (int k = r + 1; k < NQ; k++) s -= a[r * NQ + k] * b[k];
        b[r] = s / a[r * NQ + r];
    }
    return 0;
}

/* x.Ax for the lower-triangle M (full = 0) or a full symmetric matrix (full = 1). */
static double quad(const double *a, int full, const double *x)
{
    double s = 0.0;
    for (int i = 0; i < NQ; i++)
        for (int j = 0; j < NQ; j++) s += x[i] * (full ? a[i * NQ + j] : m_at(a, i, j)) * x[j];
    return s;
}

/* The fast (most negative) real root of x.Mx lam^2 + x.Cx lam + x.Kx = 0; 0 if none. */
static double fast_root(const FastMode *fm, const double *m, const double *x)
{
    double mm = quad(m, 0, x), cc = quad(fm->C, 1, x), kk = quad(fm->K, 1, x);
    for (int i = 0; i < NQ; i++) {
        cc += fm->c_drive[i] * x[i] * x[i];
        kk += fm->k_drive[i] * x[i] * x[i];
    }
    double disc = cc * cc - 4.0 * mm * kk;
    if (!(mm > 0.0) || !(disc > 0.0)) return 0.0;
    double lam = (-cc - sqrt(disc)) / (2.0 * mm);
    return isfinite(lam) && lam < 0.0 ? lam : 0.0;
}

/* One inverse-iteration step: x <- (Q(lam)^-1 Q'(lam) x) normalised, lam <- its fast root.
 * Returns the new lam (0: lost). */
static double iterate(FastMode *fm, const double *m)
{
    double q[NQ * NQ], z[NQ];
    const double lam = fm->lam;
    for (int i = 0; i < NQ; i++) {
        double s = 0.0;
        for (int j = 0; j < NQ; j++) {
            double mij = m_at(m, i, j), cij = fm->C[i * NQ + j];
            if (i == j) cij += fm->c_drive[i];
            q[i * NQ + j] = lam * lam * mij + lam * cij + fm->K[i * NQ + j];
            if (i == j) q[i * NQ + j] += fm->k_drive[i];
            s += (2.0 * lam * mij + cij) * fm->x[j];
        }
        z[i] = s;
    }
    for (int i = 0; i < NQ; i++) /* constrained coordinates do not move in the mode */
        if (fm->constrained[i]) {
            for (int j = 0; j < NQ; j++) q[i * NQ + j] = q[j * NQ + i] = 0.0;
            q[i * NQ + i] = 1.0;
            z[i] = 0.0;
        }
    if (lu_solve(q, z)) return 0.0;
    double norm = 0.0;
    for (int i = 0; i < NQ; i++) norm += z[i] * z[i];
    norm = sqrt(norm);
    if (!(norm > 0.0) || !isfinite(norm)) return 0.0;
    for (int i = 0; i < NQ; i++) fm->x[i] = z[i] / norm;
    return fast_root(fm, m, fm->x);
}

/* The drives' stiffness and damping at (t, y): -dF_j/dxi_j and -dF_j/dxi_j' of each servo's
 * force (the rope's clipped where slack), by central differences. */
static void drive_terms(FastMode *fm, double t, const double *y, const Drive *drives)
{
    for (int j = 0; j < NQ; j++) {
        const Drive *d = &drives[j];
        fm->k_drive[j] = fm->c_drive[j] = 0.0;
        if (d->mode != MODE_SERVO) continue;
        double q = y[j], u = y[NQ + j], f[4];
        const double dq[4][2] = {{FD_STEP, 0}, {-FD_STEP, 0}, {0, FD_STEP}, {0, -FD_STEP}};
        for (int k = 0; k < 4; k++) {
            f[k] = crane_servo_force(d, t, q + dq[k][0], u + dq[k][1]);
            if (d->unilateral && f[k] > 0.0) f[k] = 0.0;
        }
        fm->k_drive[j] = -(f[0] - f[1]) / (2.0 * FD_STEP);
        fm->c_drive[j] = -(f[2] - f[3]) / (2.0 * FD_STEP);
    }
}

void crane_fast_mode_start(FastMode *fm, int coordinate, double t, const double *y,
                           const double *p, const Drive *drives, const LoadContact *contact,
                           double min_rate)
{
    double m[CRANE_MF_SIZE], plus[CRANE_MF_SIZE], minus[CRANE_MF_SIZE], yp[CRANE_NY];
    memset(fm, 0, sizeof(*fm));
    if (coordinate < 0 || coordinate >= NQ) return;
    if (contact && contact->active) return;
    const Drive *length = &drives[LENGTH_COORDINATE];
    if (length->mode != MODE_FROZEN && (length->travel != 0.0 || length->engine)) return;
    for (int j = 0; j < NQ; j++)
        fm->constrained[j] = drives[j].mode == MODE_PRESCRIBED || drives[j].mode == MODE_FROZEN;
    if (fm->constrained[coordinate]) return;
    crane_mass_forcing(y, y + NQ, p, m);
    drive_terms(fm, t, y, drives);
    /* the start: M^-1 e_coordinate, the shape a force on the coordinate accelerates */
    double mc[NQ * NQ];
    for (int i = 0; i < NQ; i++)
        for (int j = 0; j < NQ; j++) mc[i * NQ + j] = m_at(m, i, j);
    for (int i = 0; i < NQ; i++) {
        fm->x[i] = i == coordinate ? 1.0 : 0.0;
        if (fm->constrained[i])
            for (int j = 0; j < NQ; j++) mc[i * NQ + j] = mc[j * NQ + i] = i == j ? 1.0 : 0.0;
    }
    if (lu_solve(mc, fm->x)) return;
    /* the damper's rate on the inertia the coordinate sees with the rest free, C_cc (M^-1)_cc,
     * is within about 20 % of the mode's (docs/model.md, section 7): well below the rate
     * that pays, the structure's K and C are not worth differencing */
    if (fm->c_drive[coordinate] * fm->x[coordinate] < PRECHECK_FRACTION * min_rate) return;
    for (int j = 0; j < 2 * NQ; j++) { /* column j of -df/dq (K) or -df/du (C) */
        memcpy(yp, y, sizeof(yp));
        yp[j] = y[j] + FD_STEP;
        crane_mass_forcing(yp, yp + NQ, p, plus);
        yp[j] = y[j] - FD_STEP;
        crane_mass_forcing(yp, yp + NQ, p, minus);
        double *a = j < NQ ? fm->K : fm->C;
        for (int i = 0; i < NQ; i++)
            a[i * NQ + j % NQ] = -(plus[NQ * NQ + i] - minus[NQ * NQ + i]) / (2.0 * FD_STEP);
    }
    for (int i = 0; i < NQ; i++) /* the symmetric parts: conservative stiffness, damping */
        for (int j = 0; j < i; j++) {
            double k = 0.5 * (fm->K[i * NQ + j] + fm->K[j * NQ + i]);
            double c = 0.5 * (fm->C[i * NQ + j] + fm->C[j * NQ + i]);
            fm->K[i * NQ + j] = fm->K[j * NQ + i] = k;
            fm->C[i * NQ + j] = fm->C[j * NQ + i] = c;
        }
    fm->lam = fast_root(fm, m, fm->x);
    for (int it = 0; it < START_ITERATIONS && fm->lam < 0.0; it++) {
        double before = fm->lam;
        fm->lam = iterate(fm, m);
        if (fabs(fm->lam - before) <= START_TOLERANCE * fabs(before)) {
            /* worth it only where the mode sets the explicit step well below the chassis'
             * (a slower one costs more per step than it saves) */
            fm->active = fm->lam < -min_rate;
            return;
        }
    }
    fm->lam = 0.0; /* did not settle: a complex pair or modes too close */
}

void crane_fast_mode_refresh(FastMode *fm, double t, const double *y, const Drive *drives,
                             const double *m_lower)
{
    if (!fm->active) return;
    drive_terms(fm, t, y, drives);
    fm->lam = iterate(fm, m_lower);
    if (!(fm->lam < 0.0)) fm->active = 0;
}

void crane_fast_mode_projector(const FastMode *fm, double t, const double *y,
                               const Drive *drives, const double *m_lower, double *dir,
                               double *left)
{
    const double lam = fm->lam, *x = fm->x, *u = y + NQ;
    for (int i = 0; i < CRANE_NY; i++) dir[i] = left[i] = 0.0;
    double norm = 0.0;
    for (int i = 0; i < NQ; i++) {
        if (fm->constrained[i]) continue;
        double mx = 0.0, cx = 0.0;
        for (int j = 0; j < NQ; j++) {
            mx += m_at(m_lower, i, j) * x[j];
            cx += fm->C[i * NQ + j] * x[j];
        }
        cx += fm->c_drive[i] * x[i];
        dir[i] = x[i];
        dir[NQ + i] = lam * x[i];
        left[i] = lam * mx + cx;
        left[NQ + i] = mx;
    }
    for (int i = 0; i < 2 * NQ; i++) norm += left[i] * dir[i];
    for (int i = 0; i < 2 * NQ; i++) left[i] /= norm;
    /* The energy integrals' rows of the mode (J e = lam e with e' = p(y): e_E = (grad p . dir)
     * / lam): the structure's dissipation 2 Phi = u.C u and the drives' power sum F_j u_j, so
     * that the part of their integrands linear in the mode is integrated with it (their
     * columns in J are zero, so left stays 0 there and left . dir = 1). */
    double d_phi = 0.0, d_drive = 0.0;
    for (int i = 0; i < NQ; i++) {
        double cd = 0.0;
        for (int j = 0; j < NQ; j++) cd += fm->C[i * NQ + j] * dir[NQ + j];
        d_phi += 2.0 * u[i] * cd;
        const Drive *d = &drives[i];
        if (d->mode != MODE_SERVO) continue;
        double force = crane_servo_force(d, t, y[i], u[i]);
        if (d->unilateral && force > 0.0) force = 0.0;
        d_drive += (-fm->k_drive[i] * dir[i] - fm->c_drive[i] * dir[NQ + i]) * u[i] +
                   force * dir[NQ + i];
    }
    dir[2 * NQ] = d_phi / lam;
    dir[2 * NQ + 1] = d_drive / lam;
}
