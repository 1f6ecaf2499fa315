/* Dormand-Prince 5(4) coefficients and dense output after Hairer's dopri5. */
#include <math.h>
#include "dopri5.h"

static const double C2 = 1.0 / 5, C3 = 3.0 / 10, C4 = 4.0 / 5, C5 = 8.0 / 9;
static const double A21 = 1.0 / 5;
static const double A31 = 3.0 / 40, A32 = 9.0 / 40;
static const double A41 = 44.0 / 45, A42 = -56.0 / 15, A43 = 32.0 / 9;
static const double A51 = 19372.0 / 6561, A52 = -25360.0 / 2187, A53 = 64448.0 / 6561,
                    A54 = -212.0 / 729;
static const double A61 = 9017.0 / 3168, A62 = -355.0 / 33, A63 = 46732.0 / 5247,
                    A64 = 49.0 / 176, A65 = -5103.0 / 18656;
static const double A71 = 35.0 / 384, A73 = 500.0 / 1113, A74 = 125.0 / 192,
                    A75 = -2187.0 / 6784, A76 = 11.0 / 84;
static const double E1 = 71.0 / 57600, E3 = -71.0 / 16695, E4 = 71.0 / 1920,
                    E5 = -17253.0 / 339200, E6 = 22.0 / 525, E7 = -1.0 / 40;
static const double D1 = -12715105075.0 / 11282082432.0, D3 = 87487479700.0 / 32700410799.0,
                    D4 = -10690763975.0 / 1880347072.0, D5 = 701980252875.0 / 199316789632.0,
                    D6 = -1453857185.0 / 822651844.0, D7 = 69997945.0 / 29380423.0;

void dopri5_stage_state(DopriWork *w, const double *y, double h, int s, double *ys)
{
    const int n = w->n;
    double (*k)[DOPRI_MAX_N] = w->k;
    switch (s) {
    case 1:
        for (int i = 0; i < n; i++) ys[i] = y[i] + h * A21 * k[0][i];
        break;
    case 2:
        for (int i = 0; i < n; i++) ys[i] = y[i] + h * (A31 * k[0][i] + A32 * k[1][i]);
        break;
    case 3:
        for (int i = 0; i < n; i++)
            ys[i] = y[i] + h * (A41 * k[0][i] + A42 * k[1][i] + A43 * k[2][i]);
        break;
    case 4:
        for (int i = 0; i < n; i++)
            ys[i] = y[i] + h * (A51 * k[0][i] + A52 * k[1][i] + A53 * k[2][i] + A54 * k[3][i]);
        break;
    case 5:
        for (int i = 0; i < n; i++)
            ys[i] = y[i] + h * (A61 * k[0][i] + A62 * k[1][i] + A63 * k[2][i] + A64 * k[3][i] +
                                A65 * k[4][i]);
        break;
    default:
        for (int i = 0; i < n; i++)
            w->y_new[i] = y[i] + h * (A71 * k[0][i] + A73 * k[2][i] + A74 * k[3][i] +
                                      A75 * k[4][i] + A76 * k[5][i]);
        for (int i = 0; i < n; i++) ys[i] = w->y_new[i];
        break;
    }
}

double dopri5_stage_time(double t, double h, int s)
{
    switch (s) {
    case 1: return t + C2 * h;
    case 2: return t + C3 * h;
    case 3: return t + C4 * h;
    case 4: return t + C5 * h;
    default: return t + h;
    }
}

double dopri5_error(const DopriWork *w, const double *y, double h, double rtol,
                    const double *atol)
{
    const int n = w->n;
    const double (*k)[DOPRI_MAX_N] = w->k;
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        double e = h * (E1 * k[0][i] + E3 * k[2][i] + E4 * k[3][i] + E5 * k[4][i] +
                        E6 * k[5][i] + E7 * k[6][i]);
        double scale = atol[i] + rtol * fmax(fabs(y[i]), fabs(w->y_new[i]));
        sum += (e / scale) * (e / scale);
    }
    return sqrt(sum / n);
}

int dopri5_attempt(rhs_fn f, void *ctx, DopriWork *w, double t, const double *y, double h,
                   double rtol, const double *atol, double *err)
{
    double ys[DOPRI_MAX_N] = {0};
    int st;
    for (int s = 1; s <= 6; s++) {
        dopri5_stage_state(w, y, h, s, ys);
        if ((st = f(ctx, dopri5_stage_time(t, h, s), ys, w->k[s]))) return st;
    }
    *err = dopri5_error(w, y, h, rtol, atol);
    return 0;
}

void dopri5_prepare_dense(DopriWork *w, const double *y_old, double h)
{
    for (int i = 0; i < w->n; i++) {
        double ydiff = w->y_new[i] - y_old[i];
        double bspl = h * w->k[0][i] - ydiff;
        w->cont[0][i] = y_old[i];
        w->cont[1][i] = ydiff;
        w->cont[2][i] = bspl;
        w->cont[3][i] = ydiff - h * w->k[6][i] - bspl;
        w->cont[4][i] = h * (D1 * w->k[0][i] + D3 * w->k[2][i] + D4 * w->k[3][i] +
                             D5 * w->k[4][i] + D6 * w->k[5][i] + D7 * w->k[6][i]);
    }
}

double dopri5_dense_component(const DopriWork *w, const double *y_old, double h, int i,
                              double theta)
{
    double ydiff = w->y_new[i] - y_old[i];
    double bspl = h * w->k[0][i] - ydiff;
    double c3 = ydiff - h * w->k[6][i] - bspl;
    double c4 = h * (D1 * w->k[0][i] + D3 * w->k[2][i] + D4 * w->k[3][i] + D5 * w->k[4][i] +
                     D6 * w->k[5][i] + D7 * w->k[6][i]);
    double th1 = 1.0 - theta;
    return y_old[i] + theta * (ydiff + th1 * (bspl + theta * (c3 + th1 * c4)));
}

void dopri5_dense(const DopriWork *w, double theta, double *y)
{
    double th1 = 1.0 - theta;
    for (int i = 0; i < w->n; i++)
        y[i] = w->cont[0][i] +
               theta * (w->cont[1][i] +
                        th1 * (w->cont[2][i] + theta * (w->cont[3][i] + th1 * w->cont[4][i])));
}

/* DOPRI5 on a harmonic oscillator x'' = -w^2 x (a test of the integrator alone; declared in
 * simulator.h for the tests). */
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
