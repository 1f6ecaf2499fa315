/* The right-hand side M(q) u' = f + Q with the drives' and the load contact's forces, for
 * CRANE_LANES states at once (one simulation per lane; lane-wise, so a lane's numbers do not
 * depend on the others), and the batch evaluations at rest. */
#include <math.h>
#include <string.h>
#include "crane_model.h"
#include "rk4.h"
#include "internal.h"
#include "simulator.h"

#define NQ CRANE_NQ
#define NY CRANE_NY

/* Generalized forces of the drives and of the load's ground contact added to f (one lane):
 * servo forces on their coordinates, the accelerations of prescribed and frozen ones in acc
 * (constrained[j] = 1), and the powers and forces reported with the state. */
typedef struct {
    double acc[NQ];
    int constrained[NQ];
    int nc;
    double p_drive, p_contact, rope_force, contact_force;
} AppliedForces;

static void applied_forces(double t, const double *y, const double *p, const Drive *drives,
                           const LoadContact *contact, double *f, AppliedForces *a)
{
    const double *q = y, *u = y + NQ;
    memset(a, 0, sizeof(*a));
    for (int j = 0; j < NQ; j++) {
        const Drive *d = &drives[j];
        double r, rd, rdd;
        switch (d->mode) {
        case MODE_FREE:
            break;
        case MODE_SERVO: {
            double force = crane_servo_force(d, t, q[j], u[j]);
            if (d->unilateral && force > 0.0) force = 0.0;
            if (d->rope) a->rope_force = -force;
            f[j] += force;
            a->p_drive += force * u[j];
            break;
        }
        case MODE_PRESCRIBED:
            crane_profile(d, t, &r, &rd, &rdd);
            a->acc[j] = rdd;
            a->constrained[j] = 1;
            a->nc++;
            break;
        default:
            a->acc[j] = 0.0;
            a->constrained[j] = 1;
            a->nc++;
            break;
        }
    }
    if (!contact || !contact->active) return;
    double pts[9 + 3 * NQ];
    crane_points(q, u, p, pts);
    double pen = contact->z_ground - pts[2];
    if (pen <= 0.0) return;
    const double *jac = pts + 9;
    double v[3] = {0, 0, 0};
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < NQ; c++) v[r] += jac[r * NQ + c] * u[c];
    double normal = contact->stiffness * pen - contact->damping * v[2];
    if (normal < 0.0) normal = 0.0;
    double fc[3] = {-contact->friction_damping * v[0], -contact->friction_damping * v[1], normal};
    a->contact_force = normal;
    for (int c = 0; c < NQ; c++) {
        double qc = jac[c] * fc[0] + jac[NQ + c] * fc[1] + jac[2 * NQ + c] * fc[2];
        f[c] += qc;
        a->p_contact += qc * u[c];
    }
}

/* Element (i, j) of a symmetric matrix stored as its lower triangle, row-major (an lvalue). */
#define M_AT(m, i, j) (*((i) >= (j) ? &(m)[(i) * NQ + (j)] : &(m)[(j) * NQ + (i)]))

/* The pivot s where it is positive; elsewhere (M not positive definite, or not a number) 1,
 * which keeps the other lanes' numbers finite, and the lane is flagged bad and refused. */
static inline crane_vd positive_pivot(crane_vd s, int *bad)
{
    const crane_vl ok = s > 0.0;
    for (int l = 0; l < CRANE_LANES; l++)
        if (!ok[l]) bad[l] = 1;
    return (crane_vd)(((crane_vl)s & ok) | ((crane_vl)CRANE_SPLAT(1.0) & ~ok));
}

/* Solves M a = b for every lane at once, in place: m (lower triangle, row-major) becomes the
 * Cholesky factor, b the solution. Lane-wise; bad[l] = 1 where M is not positive definite.
 * Every loop is unrolled (NQ is fixed): the straight-line code lets the processor overlap the
 * independent running sums of a column, which the loops kept waiting on one another (the
 * factorisation took 30 % less time, bit for bit the same numbers). */
#define UNROLLED _Pragma("GCC unroll 18")
static void cholesky_lanes(crane_vd *m, crane_vd *b, int *bad)
{
    crane_vd inv[NQ];
    UNROLLED for (int j = 0; j < NQ; j++) {
        crane_vd *rj = m + j * NQ;
        crane_vd s = rj[j];
        UNROLLED for (int k = 0; k < j; k++) s -= rj[k] * rj[k];
        inv[j] = 1.0 / crane_vsqrt(positive_pivot(s, bad));
        UNROLLED for (int i = j + 1; i < NQ; i++) {
            crane_vd *ri = m + i * NQ;
            crane_vd v = ri[j];
            UNROLLED for (int k = 0; k < j; k++) v -= ri[k] * rj[k];
            ri[j] = v * inv[j];
        }
    }
    UNROLLED for (int i = 0; i < NQ; i++) {
        const crane_vd *ri = m + i * NQ;
        crane_vd v = b[i];
        UNROLLED for (int k = 0; k < i; k++) v -= ri[k] * b[k];
        b[i] = v * inv[i];
    }
    UNROLLED for (int i = NQ - 1; i >= 0; i--) {
        crane_vd v = b[i];
        UNROLLED for (int k = i + 1; k < NQ; k++) v -= m[k * NQ + i] * b[k];
        b[i] = v * inv[i];
    }
}

void crane_rhs_lanes(RhsLane *lanes, LaneBuffers *buf)
{
    crane_vd *m = buf->mf, *f = buf->mf + NQ * NQ;
    AppliedForces applied[CRANE_LANES];
    /* M row and f of each prescribed coordinate, kept for the drive's work after the solve */
    double saved[CRANE_LANES][NQ][NQ + 1];
    int prescribed[CRANE_LANES][NQ], n_prescribed[CRANE_LANES] = {0}, bad[CRANE_LANES] = {0};
    for (int l = 0; l < CRANE_LANES; l++) {
        if (!lanes[l].y) continue;
        for (int i = 0; i < NQ; i++) {
            buf->q[i][l] = lanes[l].y[i];
            buf->u[i][l] = lanes[l].y[NQ + i];
        }
    }
    crane_mass_forcing_lanes(buf->q, buf->u, buf->p, buf->mf);
    for (int l = 0; l < CRANE_LANES; l++) {
        RhsLane *ln = &lanes[l];
        if (!ln->y) continue;
        if (ln->m_out) /* M as generated, before the constraints and the factorisation */
            for (int i = 0; i < NQ; i++)
                for (int k = 0; k <= i; k++) ln->m_out[i * NQ + k] = m[i * NQ + k][l];
        AppliedForces *a = &applied[l];
        double fl[NQ], ek = 0.0;
        const double *u = ln->y + NQ;
        for (int i = 0; i < NQ; i++) fl[i] = f[i][l];
        applied_forces(ln->t, ln->y, ln->p, ln->drives, ln->contact, fl, a);
        if (ln->extra) { /* before the factorisation overwrites M */
            for (int i = 0; i < NQ; i++)
                for (int k = 0; k < NQ; k++) ek += 0.5 * u[i] * M_AT(m, i, k)[l] * u[k];
            ln->extra[0] = ek;
            ln->extra[1] = a->rope_force;
            ln->extra[2] = a->contact_force;
            ln->extra[3] = 0.0;
        }
        for (int i = 0; i < NQ; i++) f[i][l] = fl[i];
        if (a->nc == 0) continue;
        /* Constrained coordinates: their accelerations are known. The free ones solve
         * M_ff a_f = f_f - M_fc a_c; rows and columns of the constrained ones become the
         * identity (b = a_c), which leaves the free block's factorisation unchanged. */
        for (int j = 0; j < NQ; j++) {
            if (ln->drives[j].mode != MODE_PRESCRIBED) continue;
            double *row = saved[l][n_prescribed[l]];
            prescribed[l][n_prescribed[l]++] = j;
            for (int k = 0; k < NQ; k++) row[k] = M_AT(m, j, k)[l];
            row[NQ] = fl[j];
        }
        for (int i = 0; i < NQ; i++) {
            if (a->constrained[i]) continue;
            double v = fl[i];
            for (int c = 0; c < NQ; c++)
                if (a->constrained[c]) v -= M_AT(m, i, c)[l] * a->acc[c];
            f[i][l] = v;
        }
        for (int c = 0; c < NQ; c++) {
            if (!a->constrained[c]) continue;
            for (int k = 0; k < NQ; k++) M_AT(m, c, k)[l] = 0.0;
            m[c * NQ + c][l] = 1.0;
            f[c][l] = a->acc[c];
        }
    }
    cholesky_lanes(m, f, bad);
    for (int l = 0; l < CRANE_LANES; l++) {
        RhsLane *ln = &lanes[l];
        if (!ln->y) continue;
        ln->status = 0;
        if (bad[l]) {
            ln->status = STATUS_NOT_POSITIVE_DEFINITE;
            continue;
        }
        const AppliedForces *a = &applied[l];
        const double *u = ln->y + NQ;
        double *dy = ln->dy, p_drive = a->p_drive;
        for (int j = 0; j < NQ; j++) {
            dy[j] = u[j];
            dy[NQ + j] = a->constrained[j] ? a->acc[j] : f[j][l];
        }
        for (int n = 0; n < n_prescribed[l]; n++) { /* a prescribed drive's work */
            const double *row = saved[l][n];
            double lam = -row[NQ];
            for (int k = 0; k < NQ; k++) lam += row[k] * dy[NQ + k];
            p_drive += lam * u[prescribed[l][n]];
        }
        dy[2 * NQ] = buf->mf[NQ * NQ + NQ][l]; /* 2 Phi, generated with M and f */
        dy[2 * NQ + 1] = p_drive;
        dy[2 * NQ + 2] = a->p_contact;
        for (int k = 0; k < NY; k++)
            if (!isfinite(dy[k])) {
                ln->status = STATUS_NOT_FINITE;
                break;
            }
    }
}

void crane_lane_buffers_fill(LaneBuffers *buf, const double *y, const double *p)
{
    for (int l = 0; l < CRANE_LANES; l++) crane_lane_parameters(buf, l, p);
    for (int i = 0; i < NQ; i++)
        for (int l = 0; l < CRANE_LANES; l++) {
            buf->q[i][l] = y[i];
            buf->u[i][l] = y[NQ + i];
        }
}

void crane_lane_parameters(LaneBuffers *buf, int lane, const double *p)
{
    for (int i = 0; i < CRANE_NP; i++) buf->p[i][lane] = p[i];
}

int crane_rhs(double t, const double *y, const double *p, const Drive *drives,
              const LoadContact *contact, double *dy, double *extra)
{
    LaneBuffers buf;
    RhsLane lanes[CRANE_LANES] = {{0}};
    crane_lane_buffers_fill(&buf, y, p);
    lanes[0] = (RhsLane){t, y, p, drives, contact, dy, extra, 0, NULL};
    crane_rhs_lanes(lanes, &buf);
    return lanes[0].status;
}

int crane_rest_forces(double t, const double *q, const double *p, const Drive *drives,
                      const LoadContact *contact, const int *used, double *out, int count)
{
    const double zero[NQ] = {0.0};
    double y[NY], dy[NY], mf[CRANE_MF_SIZE];
    for (int k = 0; k < count; ++k) {
        const double *qk = q + (long)k * NQ;
        memset(y, 0, sizeof y);
        memcpy(y, qk, NQ * sizeof(double));
        int status = crane_rhs(t, y, p, drives, contact, dy, NULL);
        if (status != 0)
            return status;
        crane_mass_forcing(qk, zero, p, mf);
        for (int i = 0; i < NQ; ++i) {
            double s = 0.0;
            for (int j = 0; j < NQ; ++j)
                if (used[j])
                    s += M_AT(mf, i, j) * dy[NQ + j];
            out[(long)k * NQ + i] = s;
        }
    }
    return 0;
}

int crane_lane_count(void)
{
    return CRANE_LANES;
}

int crane_parameter_count(void)
{
    return CRANE_NP;
}
