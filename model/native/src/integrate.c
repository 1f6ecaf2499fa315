/* The integration loop: RK4 (rk4.h) with PI step-size control, monitoring, samples and engine
 * releases, for several independent simulations in lockstep, CRANE_LANES at a time.
 *
 * Each lane runs its own simulation with its own time, step size and accept/reject decisions;
 * only the evaluation of M, f and 2 Phi is shared (crane_mass_forcing_lanes, one lane each).
 * Lane arithmetic is lane-wise, so a simulation's numbers are the same bit for bit whichever
 * lane it runs in and whatever the others run: a batch gives what a batch of one gives.
 * A lane whose simulation ends takes the next job of the batch. */
#include <math.h>
#include <string.h>
#include "crane_model.h"
#include "rk4.h"
#include "internal.h"
#include "simulator.h"

#define NQ CRANE_NQ
#define NY CRANE_NY
#define LANES CRANE_LANES
/* Accepted steps between refreshes of the fast mode (fastmode.c): one inverse-iteration step
 * (an 18 x 18 factorisation) costs about a third of a step; M moves little in 8 steps. */
#define FAST_MODE_REFRESH_STEPS 8
/* The step at a stability bound (docs/model.md, section 7): step control grows the step past
 * the bound of a lightly damped mode, the mode grows until the error rejects the step, and
 * again a few steps later (every rejection costs a whole step). So a rejection within
 * CAP_WINDOW_STEPS accepted steps of one at a size within CAP_SAME_SIZE of it caps the next
 * cfg->stability_cap_steps accepted steps at CAP_FRACTION of the smaller; rejected again under
 * the cap, the cap falls again, so it settles just under the bound. A one-off rejection (a
 * drive's ramp starting) sets no cap. A cap only makes steps smaller; the error control is the
 * same. */
#define CAP_FRACTION 0.97
#define CAP_SAME_SIZE 0.1
#define CAP_WINDOW_STEPS 64

enum { EVAL_START, EVAL_STAGE, EVAL_RELEASE }; /* what a lane's pending evaluation is for */

typedef struct {
    const SimJob *job; /* NULL: the lane is idle */
    StepWork w;
    double y[NY];  /* state at t (the last accepted step's end) */
    double ys[NY]; /* the state of the pending evaluation, at t_eval */
    double t, t_eval, h, err_old, fac, next_sample;
    double h_cap;  /* the step's cap after a rejection, s */
    double h_rejected;  /* the size of the last step rejected for its error, s (0: none) */
    int since_rejected; /* accepted steps since */
    int cap_steps; /* accepted steps the cap still holds for */
    int pending, stage, n_samples;
    long n_rhs;
    FastMode fm;
    double m_eval[NQ * NQ]; /* M at the last step's end, when the fast mode is refreshed there */
} Lane;

static const double *support_stiffness(const SimJob *job)
{
    return job->p + CRANE_CT_INDEX;
}

static void lane_finish(Lane *ln, int status)
{
    SimResult *res = ln->job->res;
    res->status = status;
    res->t_final = ln->t;
    res->n_rhs = ln->n_rhs;
    res->n_samples = ln->n_samples;
    memcpy(res->y_final, ln->y, sizeof(ln->y));
    ln->job = NULL;
}

static void lane_evaluate(Lane *ln, int pending, int stage, double t, const double *y)
{
    ln->pending = pending;
    ln->stage = stage;
    ln->t_eval = t;
    if (y != ln->ys) memcpy(ln->ys, y, sizeof(ln->ys));
}

static void lane_request_stage(Lane *ln, int s)
{
    rk4_stage_state(&ln->w, ln->y, ln->h, s, ln->ys);
    lane_evaluate(ln, EVAL_STAGE, s, rk4_stage_time(ln->t, ln->h, s), ln->ys);
}

/* The integrator's exact linear part from the fast mode's projector at M (or none). */
static void lane_set_exact_part(Lane *ln, const double *m_lower)
{
    double dir[NY], left[NY];
    if (!ln->fm.active) {
        rk4_clear_exact_part(&ln->w);
        return;
    }
    crane_fast_mode_projector(&ln->fm, ln->t, ln->y, ln->job->drives, m_lower, dir, left);
    rk4_set_exact_part(&ln->w, ln->fm.lam, dir, left);
}

/* Whether the pending evaluation (a step's last stage) is where the fast mode is refreshed. */
static int lane_refreshes_at(const Lane *ln)
{
    return ln->fm.active && ln->pending == EVAL_STAGE && ln->stage == RK_LAST &&
           ln->fm.since + 1 >= FAST_MODE_REFRESH_STEPS;
}

static void lane_begin_step(Lane *ln)
{
    const SimConfig *cfg = ln->job->cfg;
    const SimResult *res = ln->job->res;
    if (!(ln->t < cfg->t_end)) {
        lane_finish(ln, STATUS_END);
        return;
    }
    if (res->n_steps + res->n_rejected >= cfg->max_steps) {
        lane_finish(ln, STATUS_MAX_STEPS);
        return;
    }
    if (ln->h > cfg->h_max) ln->h = cfg->h_max;
    if (ln->cap_steps > 0 && ln->h > ln->h_cap) ln->h = ln->h_cap;
    if (ln->t + ln->h > cfg->t_end) ln->h = cfg->t_end - ln->t;
    if (ln->h < cfg->h_min) {
        lane_finish(ln, STATUS_STEP_TOO_SMALL);
        return;
    }
    rk4_set_step(&ln->w, ln->h);
    lane_request_stage(ln, 1);
}

static void lane_reject(Lane *ln, double factor)
{
    ln->job->res->n_rejected++;
    ln->h *= factor;
    lane_begin_step(ln);
}

static void lane_start(Lane *ln, const SimJob *job)
{
    const SimConfig *cfg = job->cfg;
    SimResult *res = job->res;
    ln->job = job;
    ln->t = 0.0;
    ln->h = cfg->h_init;
    ln->err_old = 1e-4;
    ln->cap_steps = 0;
    ln->h_rejected = 0.0;
    ln->since_rejected = 0;
    ln->n_rhs = 0;
    ln->n_samples = 0;
    ln->next_sample = 0.0;
    ln->w.n = NY;
    memset(res, 0, sizeof(*res));
    for (int i = 0; i < 4; i++) {
        res->min_force[i] = INFINITY;
        res->max_force[i] = -INFINITY;
    }
    memcpy(ln->y, job->y0, sizeof(ln->y));
    if (!(cfg->t_end > 0) || !(cfg->rtol > 0) || !(ln->h > 0) || !(cfg->h_max > 0)) {
        lane_finish(ln, STATUS_BAD_INPUT);
        return;
    }
    int st = crane_monitor(cfg, res, support_stiffness(job), job->drives, 0.0, ln->y);
    if (st) {
        lane_finish(ln, st);
        return;
    }
    crane_fast_mode_start(&ln->fm, cfg->damper_coordinate, 0.0, ln->y, job->p, job->drives,
                          job->contact, cfg->fast_mode_min_rate);
    if (ln->fm.active) {
        double mf[CRANE_MF_SIZE];
        crane_mass_forcing(ln->y, ln->y + NQ, job->p, mf);
        lane_set_exact_part(ln, mf);
    } else {
        rk4_clear_exact_part(&ln->w);
    }
    lane_evaluate(ln, EVAL_START, 0, 0.0, ln->y);
}

/* An accepted step from (t, y) of size h with error err: monitor, sample, move on. */
static void lane_accept(Lane *ln, double err)
{
    const SimJob *job = ln->job;
    const SimConfig *cfg = job->cfg;
    SimResult *res = job->res;
    const double *ct = support_stiffness(job);
    StepWork *w = &ln->w;
    double h = ln->h;
    /* PI step-size control (Hairer: alpha = 0.7 / (q + 1), beta = 0.04; the estimate's order
     * q is 3). */
    double fac = 0.9 * pow(err, -0.7 / 4) * pow(ln->err_old, 0.04);
    if (err == 0.0) fac = 5.0;
    fac = fmin(5.0, fmax(0.2, fac));
    ln->err_old = fmax(err, 1e-4);
    if (ln->cap_steps > 0) ln->cap_steps--;
    ln->since_rejected++;
    int st = crane_monitor_midpoint(cfg, res, ct, job->drives, w, ln->y, ln->t, h);
    if (st) { /* stopped at a lift-off between the step's ends: end there */
        double ymid[NY];
        rk4_dense(w, ln->y, h, 0.5, ymid);
        ln->t += 0.5 * h;
        memcpy(ln->y, ymid, sizeof(ln->y));
        lane_finish(ln, st);
        return;
    }
    double t_new = ln->t + h;
    while (ln->n_samples > 0 && ln->n_samples < cfg->max_samples &&
           ln->next_sample <= t_new + 1e-12) {
        double ys[NY];
        rk4_dense(w, ln->y, h, (ln->next_sample - ln->t) / h, ys);
        crane_write_sample(job->samples + (long)ln->n_samples * CRANE_SAMPLE_STRIDE,
                           ln->next_sample, ys, job->p, job->drives, job->contact, ct);
        ln->n_samples++;
        ln->next_sample = ln->n_samples * cfg->sample_dt;
    }
    for (int i = 0; i < 4; i++) {
        double f2 = fabs(ct[i] * w->k[RK_LAST][NQ + i]);
        if (f2 > res->max_abs_force_rate2[i]) res->max_abs_force_rate2[i] = f2;
    }
    if (0.5 * h > res->max_monitor_gap_s) res->max_monitor_gap_s = 0.5 * h;
    ln->t = t_new;
    memcpy(ln->y, w->y_new, sizeof(ln->y));
    memcpy(w->k[0], w->k[RK_LAST], sizeof(w->k[0]));
    if (ln->fm.active && ++ln->fm.since >= FAST_MODE_REFRESH_STEPS) {
        ln->fm.since = 0;
        crane_fast_mode_refresh(&ln->fm, ln->t, ln->y, job->drives, ln->m_eval);
        lane_set_exact_part(ln, ln->m_eval);
    }
    res->n_steps++;
    if ((st = crane_monitor(cfg, res, ct, job->drives, ln->t, ln->y))) {
        lane_finish(ln, st);
        return;
    }
    st = crane_release_engines(job->drives, ln->t, ln->y);
    if (st < 0) {
        lane_finish(ln, st);
        return;
    }
    if (st > 0) { /* a released drive changes the force law: k[0] again, then the step */
        ln->fac = fac;
        lane_evaluate(ln, EVAL_RELEASE, 0, ln->t, ln->y);
        return;
    }
    ln->h *= fac;
    lane_begin_step(ln);
}

/* The pending evaluation has been written (status st): take the lane's next move. */
static void lane_deliver(Lane *ln, int st)
{
    const SimJob *job = ln->job;
    const SimConfig *cfg = job->cfg;
    switch (ln->pending) {
    case EVAL_START:
        if (st) {
            lane_finish(ln, st);
            return;
        }
        if (cfg->sample_dt > 0 && cfg->max_samples > 0) {
            crane_write_sample(job->samples, ln->t, ln->y, job->p, job->drives, job->contact,
                               support_stiffness(job));
            ln->n_samples = 1;
            ln->next_sample = cfg->sample_dt;
        }
        lane_begin_step(ln);
        return;
    case EVAL_RELEASE:
        if (st) {
            lane_finish(ln, st);
            return;
        }
        ln->h *= ln->fac;
        lane_begin_step(ln);
        return;
    default:
        if (st == STATUS_NOT_FINITE) {
            lane_reject(ln, 0.25);
            return;
        }
        if (st) {
            lane_finish(ln, st);
            return;
        }
        if (ln->stage < RK_LAST) {
            lane_request_stage(ln, ln->stage + 1);
            return;
        }
        double err = rk4_error(&ln->w, ln->y, ln->h, cfg->rtol, cfg->atol);
        if (!isfinite(err)) {
            lane_reject(ln, 0.25);
            return;
        }
        if (err <= 1.0) {
            lane_accept(ln, err);
            return;
        }
        if (cfg->stability_cap_steps > 0 && ln->h_rejected > 0.0 &&
            ln->since_rejected <= CAP_WINDOW_STEPS &&
            fabs(ln->h / ln->h_rejected - 1.0) < CAP_SAME_SIZE) {
            ln->h_cap = CAP_FRACTION * fmin(ln->h, ln->h_rejected);
            ln->cap_steps = cfg->stability_cap_steps;
        }
        ln->h_rejected = ln->h;
        ln->since_rejected = 0;
        lane_reject(ln, fmax(0.2, 0.9 * pow(err, -0.25)));
        return;
    }
}

/* Starts jobs in lane l until one is running (its parameters into the lane) or none is left. */
static void lane_fill(Lane *ln, int l, const SimJob *jobs, int count, int *next,
                      LaneBuffers *buf)
{
    while (ln->job == NULL && *next < count) {
        const SimJob *job = &jobs[(*next)++];
        crane_lane_parameters(buf, l, job->p);
        lane_start(ln, job);
    }
}

int crane_simulate_batch(SimJob *jobs, int count)
{
    Lane lanes[LANES];
    LaneBuffers buf;
    RhsLane eval[LANES];
    if (count <= 0) return 0;
    crane_lane_buffers_fill(&buf, jobs[0].y0, jobs[0].p);
    int next = 0;
    for (int l = 0; l < LANES; l++) {
        lanes[l].job = NULL;
        lane_fill(&lanes[l], l, jobs, count, &next, &buf);
    }
    for (;;) {
        int running = 0;
        for (int l = 0; l < LANES; l++) {
            Lane *ln = &lanes[l];
            eval[l] = (RhsLane){0};
            if (!ln->job) continue;
            running = 1;
            double *dy = ln->pending == EVAL_STAGE ? ln->w.k[ln->stage] : ln->w.k[0];
            eval[l] = (RhsLane){ln->t_eval, ln->ys, ln->job->p, ln->job->drives,
                                ln->job->contact, dy, NULL, 0,
                                lane_refreshes_at(ln) ? ln->m_eval : NULL};
        }
        if (!running) return 0;
        crane_rhs_lanes(eval, &buf);
        for (int l = 0; l < LANES; l++) {
            Lane *ln = &lanes[l];
            if (!ln->job) continue;
            ln->n_rhs++;
            lane_deliver(ln, eval[l].status);
            lane_fill(ln, l, jobs, count, &next, &buf);
        }
    }
}
