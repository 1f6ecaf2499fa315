/* Compiled simulator of the truck-crane model: drives, load contact, RK4 integration.
 * Hand-written; the equations of motion come from generated/crane_model.c. SI units. */
#ifndef CRANE_SIMULATOR_H
#define CRANE_SIMULATOR_H

#define CRANE_NQ 18
#define CRANE_NY 39 /* q[18], u[18], dissipated energy, drive work, contact work */
#define CRANE_SAMPLE_STRIDE 49

/* Coordinate modes. */
#define MODE_FREE 0       /* elastic coordinate, no drive */
#define MODE_SERVO 1      /* compliant drive following a reference profile */
#define MODE_PRESCRIBED 2 /* rigid drive: the coordinate follows the reference exactly */
#define MODE_FROZEN 3     /* held at its initial value (reduced models) */

typedef struct {
    int mode;
    int unilateral;   /* 1: the force can only pull the coordinate down (rope: slack at < 0) */
    int rope;         /* 1: stiffness / (rope_falls * xi + rope_extra_m) (elastic rope) */
    double hold;      /* constant generalized force holding the static state (N or N m) */
    double stiffness; /* servo stiffness (N/m, N m/rad); rope: falls^2 E A (N) */
    double damping;   /* servo damping (N s/m, N m s/rad) */
    double rope_falls;
    double rope_extra_m;
    double start;   /* reference value at t = 0 */
    double t0;      /* time the motion starts, s */
    double travel;  /* signed travel of the reference, m or rad */
    double v_max;   /* peak speed, > 0, m/s or rad/s */
    double t_acc;   /* acceleration ramp, s */
    double t_dec;   /* deceleration ramp, s; engine: the brake's stopping time */
    /* Drive law "engine" (docs/model.md, 4.1), when engine = 1: from t0 the generalized force is
     * base + s lambda M_stall - (M_stall / no_load_speed) xi' - friction tanh(xi' / friction_speed)
     * (s the sign of travel, lambda rising linearly from 0 to 1 over t_startup), until the
     * coordinate passes start + travel or t reaches t_latest (the operator releases). Then the
     * brake: the servo law above to a reference that starts where the force is continuous and
     * comes to rest within t_dec. Before t0 the servo holds the start. The integration sets
     * released, t_release, r_release, v_release. */
    int engine;
    double stall;          /* M_stall > 0, N m or N */
    double no_load_speed;  /* > 0, rad/s or m/s */
    double friction;       /* Coulomb friction >= 0, N m or N */
    double friction_speed; /* > 0: speed over which the friction builds up (regularised) */
    double base;           /* force at zero motor torque and speed (the static hold), N m or N */
    double t_startup;      /* s, >= 0 */
    double target;         /* release where s (xi - target) >= 0, m or rad */
    double t_latest;       /* s (absolute) */
    int late_fails;        /* 1: reaching t_latest short of the target is STATUS_ENGINE_LATE */
    int released;          /* 1: released at the target, 2: at t_latest */
    double t_release;
    double r_release;
    double v_release;
} Drive;

typedef struct {
    int active;
    double z_ground;          /* load centre height (frame 2) at which contact begins, m */
    double stiffness;         /* N/m */
    double damping;           /* N s/m */
    double friction_damping;  /* horizontal viscous drag while in contact, N s/m */
} LoadContact;

typedef struct {
    double t_end;
    double rtol;
    double atol[CRANE_NY];
    double h_init;
    double h_max;
    double h_min;
    long max_steps;
    double sample_dt;   /* <= 0: no samples */
    int max_samples;
    int stop_on_liftoff;
    double force_threshold[4]; /* lift-off when c_t,i xi_i < threshold, N */
    double q_min[CRANE_NQ];    /* validated range */
    double q_max[CRANE_NQ];
    /* The coordinate whose servo damping each step integrates exactly (exponential RK4,
     * rk4.c; the luffing drive, whose overdamped mode set the step); -1: classical RK4. Only
     * where that mode relaxes faster than fast_mode_min_rate (1/s): slower, it saves too few
     * steps to pay for its cost per step (docs/model.md, section 7). */
    int damper_coordinate;
    double fast_mode_min_rate;
    /* Where steps of about the same size are rejected for their error twice in a row, the
     * next this many accepted steps are capped just under that size (0: never; integrate.c):
     * where a lightly damped mode's stability sets the step, step control otherwise grows the
     * step past that bound again and again, and every rejection costs a whole step. */
    int stability_cap_steps;
} SimConfig;

#define STATUS_END 0
#define STATUS_LIFTOFF 1
#define STATUS_STEP_TOO_SMALL -1
#define STATUS_MAX_STEPS -2
#define STATUS_NOT_FINITE -3
#define STATUS_OUT_OF_RANGE -4
#define STATUS_NOT_POSITIVE_DEFINITE -5
#define STATUS_BAD_INPUT -6
#define STATUS_ENGINE_LATE -7 /* an engine drive had not reached its target by t_latest */

typedef struct {
    int status;
    int detail;          /* coordinate index for OUT_OF_RANGE, support for LIFTOFF */
    double t_final;
    long n_rhs;
    long n_steps;
    long n_rejected;
    double min_force[4];
    double t_min_force[4];
    double slew_at_min_force[4];
    double max_force[4];
    double t_max_force[4];
    double max_rope_force;
    double max_abs_boom_deflection_v; /* |xi_8 xi_15|, m */
    double max_abs_boom_deflection_h; /* |xi_7 xi_15|, m */
    double max_abs_bearing;           /* |xi_14|, rad */
    int n_samples;
    double max_abs_force_rate2[4]; /* max |d2F_i/dt2| at accepted steps, N/s^2 */
    double max_monitor_gap_s;      /* largest time between two monitored states, s */
    double y_final[CRANE_NY];
} SimResult;

/* One simulation of a batch: its inputs and where its outputs go. */
typedef struct {
    const double *p;            /* the runtime parameters (generated/layout.json) */
    const double *y0;           /* initial augmented state, CRANE_NY values */
    Drive *drives;              /* CRANE_NQ drives; engine releases are written back */
    const LoadContact *contact; /* NULL: no load contact */
    const SimConfig *cfg;
    SimResult *res;
    double *samples; /* cfg->max_samples rows of CRANE_SAMPLE_STRIDE (used if sample_dt > 0) */
} SimJob;

/* Derivative of the augmented state; returns a status (0 ok). */
int crane_rhs(double t, const double *y, const double *p, const Drive *drives,
              const LoadContact *contact, double *dy, double *extra);

/* `count` independent simulations, CRANE_LANES at a time (integrate.c); each job's result is
 * the one a batch of that job alone gives, bit for bit. Returns 0. */
int crane_simulate_batch(SimJob *jobs, int count);

#define STATIC_SINGULAR -1       /* crane_solve_static: a zero pivot in the static stiffness */
#define STATIC_NOT_CONVERGED -2  /* crane_solve_static: no convergence in max_iterations */

/* Chord Newton for f(q, 0) = 0 on the n coordinates `unknowns` from q0 (the others as in q0;
 * with luff >= 0, q[luff] = elevation + q[bearing]); the result into q_out. Returns 0, a
 * STATIC_ status, or STATUS_BAD_INPUT. statics.c */
int crane_solve_static(const double *q0, const double *p, const int *unknowns, int n, int luff,
                       int bearing, double elevation, double fd_step, int max_iterations,
                       double *q_out);

/* How many simulations a batch runs side by side (CRANE_LANES). */
int crane_lane_count(void);

/* The number of runtime parameters the compiled model reads (CRANE_NP). */
int crane_parameter_count(void);

/* The generalized force at rest M (q) a (q, u = 0) on the coordinates with used[j] != 0 (drives
 * and contact included; a from crane_rhs), summed over those coordinates only, at `count`
 * states q + k NQ, into out + k NQ (the hold bound's finite-difference stiffness in one call).
 * Returns the first nonzero crane_rhs status, else 0. */
int crane_rest_forces(double t, const double *q, const double *p, const Drive *drives,
                      const LoadContact *contact, const int *used, double *out, int count);

/* Reference profile (trapezoidal speed with linear ramps) of one drive at time t. */
void crane_profile(const Drive *d, double t, double *r, double *rd, double *rdd);

/* RK4 on a harmonic oscillator x'' = -w^2 x (a test of the integrator alone). */
int rk4_oscillator(double omega, double t_end, double rtol, double atol, double *x_end,
                   double *v_end, long *n_rhs);
#endif
