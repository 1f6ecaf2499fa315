/* Drives, load-ground contact, the right-hand side M(q) u' = f + Q and the integration loop.
 * One call of crane_simulate runs a whole simulation with no Python per step. */
#include <math.h>
#include <string.h>
#include "crane_model.h"
#include "dopri5.h"
#include "simulator.h"

#define NQ CRANE_NQ
#define NY CRANE_NY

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

static inline void profile_eval(const Drive *d, double t, double *r, double *rd, double *rdd)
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

void crane_profile(const Drive *d, double t, double *r, double *rd, double *rdd)
{
    profile_eval(d, t, r, rd, rdd);
}

/* Generalized force of a servo drive (before the rope's unilateral clip): the compliant servo
 * law, or an engine drive's characteristic minus its friction between start and release. */
static inline double servo_force(const Drive *d, double t, double q, double u)
{
    if (d->engine && !d->released && t >= d->t0) {
        double sgn = d->travel < 0 ? -1.0 : 1.0;
        double lam = d->t_startup > 0.0 ? fmin(1.0, (t - d->t0) / d->t_startup) : 1.0;
        return d->base + sgn * lam * d->stall - d->stall / d->no_load_speed * u -
               d->friction * tanh(u / d->friction_speed);
    }
    double r, rd, rdd;
    profile_eval(d, t, &r, &rd, &rdd);
    double k = d->stiffness;
    if (d->rope) k = d->stiffness / (d->rope_falls * q + d->rope_extra_m);
    return d->hold + k * (r - q) + d->damping * (rd - u);
}

static inline double mat(const double *m, int i, int j)
{
    return i >= j ? m[i * NQ + j] : m[j * NQ + i]; /* generated: lower triangle */
}

/* Solves a x = b in place for the symmetric positive definite n x n matrix a (row-major, lower
 * part used; overwritten by its Cholesky factor). Returns 0, or -1 if a is not SPD. The inverse
 * diagonal avoids divisions in the inner loops. */
static int cholesky_solve(double *a, int n, double *b)
{
    double inv[NQ];
    for (int j = 0; j < n; j++) {
        const double *rj = a + j * n;
        double s = rj[j];
        for (int k = 0; k < j; k++) s -= rj[k] * rj[k];
        if (!(s > 0.0)) return -1;
        inv[j] = 1.0 / sqrt(s);
        for (int i = j + 1; i < n; i++) {
            double *ri = a + i * n;
            double v = ri[j];
            for (int k = 0; k < j; k++) v -= ri[k] * rj[k];
            ri[j] = v * inv[j];
        }
    }
    for (int i = 0; i < n; i++) {
        const double *ri = a + i * n;
        double v = b[i];
        for (int k = 0; k < i; k++) v -= ri[k] * b[k];
        b[i] = v * inv[i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double v = b[i];
        for (int k = i + 1; k < n; k++) v -= a[k * n + i] * b[k];
        b[i] = v * inv[i];
    }
    return 0;
}

void crane_forcing_at_rest(const double *q, const double *p, double *f_out, int count)
{
    const double zero[NQ] = {0.0};
    double mf[NQ * NQ + NQ + 1];
    for (int k = 0; k < count; ++k) {
        crane_mass_forcing(q + (long)k * NQ, zero, p, mf);
        for (int i = 0; i < NQ; ++i)
            f_out[(long)k * NQ + i] = mf[NQ * NQ + i];
    }
}

/* extra (optional, 4 values): kinetic energy J, rope force N, load contact force N, unused */
int crane_rhs(double t, const double *y, const double *p, const Drive *drives,
              const LoadContact *contact, double *dy, double *extra)
{
    const double *q = y, *u = y + NQ;
    double mf[NQ * NQ + NQ + 1];
    crane_mass_forcing(q, u, p, mf);
    double *m = mf, *f = mf + NQ * NQ;
    double acc[NQ];
    int free_idx[NQ], nf = 0, constrained[NQ], nc = 0;
    double p_drive = 0.0, p_contact = 0.0, rope_force = 0.0, contact_force = 0.0;
    for (int j = 0; j < NQ; j++) {
        const Drive *d = &drives[j];
        double r, rd, rdd;
        switch (d->mode) {
        case MODE_FREE:
            free_idx[nf++] = j;
            break;
        case MODE_SERVO: {
            double force = servo_force(d, t, q[j], u[j]);
            if (d->unilateral && force > 0.0) force = 0.0;
            if (d->rope) rope_force = -force;
            f[j] += force;
            p_drive += force * u[j];
            free_idx[nf++] = j;
            break;
        }
        case MODE_PRESCRIBED:
            profile_eval(d, t, &r, &rd, &rdd);
            acc[j] = rdd;
            constrained[nc++] = j;
            break;
        default:
            acc[j] = 0.0;
            constrained[nc++] = j;
            break;
        }
    }
    if (contact && contact->active) {
        double pts[9 + 3 * NQ];
        crane_points(q, u, p, pts);
        double pen = contact->z_ground - pts[2];
        if (pen > 0.0) {
            const double *jac = pts + 9;
            double v[3] = {0, 0, 0};
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < NQ; c++) v[r] += jac[r * NQ + c] * u[c];
            double normal = contact->stiffness * pen - contact->damping * v[2];
            if (normal < 0.0) normal = 0.0;
            double fc[3] = {-contact->friction_damping * v[0], -contact->friction_damping * v[1],
                            normal};
            contact_force = normal;
            for (int c = 0; c < NQ; c++) {
                double qc = jac[c] * fc[0] + jac[NQ + c] * fc[1] + jac[2 * NQ + c] * fc[2];
                f[c] += qc;
                p_contact += qc * u[c];
            }
        }
    }
    double ek = 0.0;
    if (extra) { /* before the factorisation overwrites M */
        for (int i = 0; i < NQ; i++)
            for (int k = 0; k < NQ; k++) ek += 0.5 * u[i] * mat(m, i, k) * u[k];
    }
    double a_buf[NQ * NQ], b_buf[NQ];
    double *a = a_buf, *b = b_buf;
    if (nc == 0) { /* every coordinate moves: factor the generated lower triangle in place */
        a = m;
        b = f;
    } else {
        for (int i = 0; i < nf; i++) {
            int fi = free_idx[i];
            double v = f[fi];
            for (int c = 0; c < nc; c++) v -= mat(m, fi, constrained[c]) * acc[constrained[c]];
            b[i] = v;
            for (int k = 0; k <= i; k++) a[i * nf + k] = mat(m, fi, free_idx[k]);
        }
    }
    if (nf > 0 && cholesky_solve(a, nf, b)) return STATUS_NOT_POSITIVE_DEFINITE;
    for (int i = 0; i < nf; i++) acc[free_idx[i]] = b[i];
    for (int c = 0; c < nc; c++) {
        int j = constrained[c];
        if (drives[j].mode != MODE_PRESCRIBED) continue;
        double lam = -f[j];
        for (int k = 0; k < NQ; k++) lam += mat(m, j, k) * acc[k];
        p_drive += lam * u[j];
    }
    double diss = mf[NQ * NQ + NQ]; /* 2 Phi, generated with M and f */
    for (int j = 0; j < NQ; j++) {
        dy[j] = u[j];
        dy[NQ + j] = acc[j];
    }
    dy[2 * NQ] = diss;
    dy[2 * NQ + 1] = p_drive;
    dy[2 * NQ + 2] = p_contact;
    if (extra) {
        extra[0] = ek;
        extra[1] = rope_force;
        extra[2] = contact_force;
        extra[3] = 0.0;
    }
    for (int j = 0; j < NY; j++)
        if (!isfinite(dy[j])) return STATUS_NOT_FINITE;
    return 0;
}

typedef struct {
    const double *p;
    const Drive *drives;
    const LoadContact *contact;
    long n_rhs;
} CraneCtx;

int crane_rest_forces(double t, const double *q, const double *p, const Drive *drives,
                      const LoadContact *contact, const int *used, double *out, int count)
{
    const double zero[NQ] = {0.0};
    double y[NY], dy[NY], mf[NQ * NQ + NQ + 1];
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
                    s += mat(mf, i, j) * dy[NQ + j];
            out[(long)k * NQ + i] = s;
        }
    }
    return 0;
}

static int crane_rhs_cb(void *ctx, double t, const double *y, double *dy)
{
    CraneCtx *c = (CraneCtx *)ctx;
    c->n_rhs++;
    return crane_rhs(t, y, c->p, c->drives, c->contact, dy, NULL);
}

static void write_sample(double *row, double t, const double *y, const double *p,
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
    double tension = d->hold - servo_force(d, t, y[13], y[NQ + 13]);
    return tension > 0.0 ? tension : 0.0;
}

/* The operator releases an engine drive at its target, or at t_latest (an emergency stop, or
 * STATUS_ENGINE_LATE with late_fails); the brake takes over (engine_reference). Returns 1 if
 * any was released, a status < 0 on failure, else 0. */
static int release_engines(Drive *drives, double t, const double *y)
{
    int any = 0;
    for (int j = 0; j < NQ; j++) {
        Drive *d = &drives[j];
        if (d->mode != MODE_SERVO || !d->engine || d->released || t < d->t0) continue;
        double sgn = d->travel < 0 ? -1.0 : 1.0;
        int reached = sgn * (y[j] - d->target) >= 0.0;
        if (!reached && t < d->t_latest) continue;
        if (!reached && d->late_fails) return STATUS_ENGINE_LATE;
        double q = y[j], u = y[NQ + j], force = servo_force(d, t, q, u);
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
static int monitor_midpoint(const SimConfig *cfg, SimResult *res, const double *ct,
                            const Drive *drives, const DopriWork *w, const double *y_old,
                            double t, double h)
{
    static const int used[] = {0, 1, 2, 3, 11, 13, NQ + 13};
    double ym[NY] = {0};
    for (unsigned k = 0; k < sizeof(used) / sizeof(used[0]); k++)
        ym[used[k]] = dopri5_dense_component(w, y_old, h, used[k], 0.5);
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
static int monitor(const SimConfig *cfg, SimResult *res, const double *ct, const Drive *drives,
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

int crane_simulate(const double *p, const double *y0, Drive *drives,
                   const LoadContact *contact, const SimConfig *cfg, SimResult *res,
                   double *samples)
{
    static const int ct_index = 3; /* c_t0..c_t3 follow g_x2, g_y2, g_z2 in the layout */
    const double *ct = p + ct_index;
    CraneCtx ctx = {p, drives, contact, 0};
    DopriWork w;
    double y[NY], ymid[NY], t = 0.0, h = cfg->h_init, err_old = 1e-4;
    int st;
    memset(res, 0, sizeof(*res));
    for (int i = 0; i < 4; i++) {
        res->min_force[i] = INFINITY;
        res->max_force[i] = -INFINITY;
    }
    if (!(cfg->t_end > 0) || !(cfg->rtol > 0) || !(h > 0) || !(cfg->h_max > 0)) {
        res->status = STATUS_BAD_INPUT;
        return res->status;
    }
    w.n = NY;
    memcpy(y, y0, sizeof(y));
    memcpy(res->y_final, y0, sizeof(y));
    if ((st = monitor(cfg, res, ct, drives, t, y)) || (st = crane_rhs_cb(&ctx, t, y, w.k[0]))) {
        res->status = st;
        res->n_rhs = ctx.n_rhs;
        return st;
    }
    int n_samples = 0;
    double next_sample = 0.0;
    if (cfg->sample_dt > 0 && cfg->max_samples > 0) {
        write_sample(samples, t, y, p, drives, contact, ct);
        n_samples = 1;
        next_sample = cfg->sample_dt;
    }
    int status = STATUS_END;
    while (t < cfg->t_end) {
        if (res->n_steps + res->n_rejected >= cfg->max_steps) {
            status = STATUS_MAX_STEPS;
            break;
        }
        if (h > cfg->h_max) h = cfg->h_max;
        if (t + h > cfg->t_end) h = cfg->t_end - t;
        if (h < cfg->h_min) {
            status = STATUS_STEP_TOO_SMALL;
            break;
        }
        double err;
        st = dopri5_attempt(crane_rhs_cb, &ctx, &w, t, y, h, cfg->rtol, cfg->atol, &err);
        if (st == STATUS_NOT_FINITE || (st == 0 && !isfinite(err))) {
            res->n_rejected++;
            h *= 0.25;
            continue;
        }
        if (st) {
            status = st;
            break;
        }
        if (err <= 1.0) {
            /* PI step-size control (Hairer: beta = 0.04). */
            double fac = 0.9 * pow(err, -0.7 / 5) * pow(err_old, 0.04);
            if (err == 0.0) fac = 5.0;
            fac = fmin(5.0, fmax(0.2, fac));
            err_old = fmax(err, 1e-4);
            if ((st = monitor_midpoint(cfg, res, ct, drives, &w, y, t, h))) {
                status = st;
                dopri5_prepare_dense(&w, y, h);
                dopri5_dense(&w, 0.5, ymid);
                t += 0.5 * h;
                memcpy(y, ymid, sizeof(y));
                break;
            }
            if (n_samples > 0) dopri5_prepare_dense(&w, y, h);
            double t_new = t + h;
            while (n_samples > 0 && n_samples < cfg->max_samples && next_sample <= t_new + 1e-12) {
                double ys[NY];
                dopri5_dense(&w, (next_sample - t) / h, ys);
                write_sample(samples + (long)n_samples * CRANE_SAMPLE_STRIDE, next_sample, ys, p,
                             drives, contact, ct);
                n_samples++;
                next_sample = n_samples * cfg->sample_dt;
            }
            for (int i = 0; i < 4; i++) {
                double f2 = fabs(ct[i] * w.k[6][NQ + i]);
                if (f2 > res->max_abs_force_rate2[i]) res->max_abs_force_rate2[i] = f2;
            }
            if (0.5 * h > res->max_monitor_gap_s) res->max_monitor_gap_s = 0.5 * h;
            t = t_new;
            memcpy(y, w.y_new, sizeof(y));
            memcpy(w.k[0], w.k[6], sizeof(w.k[0]));
            res->n_steps++;
            if ((st = monitor(cfg, res, ct, drives, t, y))) {
                status = st;
                break;
            }
            st = release_engines(drives, t, y);
            if (st < 0 || (st > 0 && (st = crane_rhs_cb(&ctx, t, y, w.k[0])))) {
                status = st;
                break;
            }
            h *= fac;
        } else {
            res->n_rejected++;
            h *= fmax(0.2, 0.9 * pow(err, -0.2));
        }
    }
    res->status = status;
    res->t_final = t;
    res->n_rhs = ctx.n_rhs;
    res->n_samples = n_samples;
    memcpy(res->y_final, y, sizeof(y));
    return status;
}

typedef struct {
    double omega;
} OscCtx;

static int osc_rhs(void *ctx, double t, const double *y, double *dy)
{
    (void)t;
    double w = ((OscCtx *)ctx)->omega;
    dy[0] = y[1];
    dy[1] = -w * w * y[0];
    return 0;
}

int dopri_oscillator(double omega, double t_end, double rtol, double atol, double *x_end,
                     double *v_end, long *n_rhs)
{
    OscCtx ctx = {omega};
    DopriWork w;
    double y[2] = {1.0, 0.0}, at[2] = {atol, atol}, t = 0.0, h = 1e-3, err;
    w.n = 2;
    osc_rhs(&ctx, 0, y, w.k[0]);
    *n_rhs = 1;
    while (t < t_end) {
        if (t + h > t_end) h = t_end - t;
        dopri5_attempt(osc_rhs, &ctx, &w, t, y, h, rtol, at, &err);
        *n_rhs += 6;
        if (err <= 1.0) {
            t += h;
            y[0] = w.y_new[0];
            y[1] = w.y_new[1];
            w.k[0][0] = w.k[6][0];
            w.k[0][1] = w.k[6][1];
            h *= fmin(5.0, fmax(0.2, 0.9 * pow(fmax(err, 1e-10), -0.2)));
        } else {
            h *= fmax(0.2, 0.9 * pow(err, -0.2));
        }
    }
    *x_end = y[0];
    *v_end = y[1];
    return 0;
}
