/* Classical Runge-Kutta 4 with an embedded order-3 estimate (first same as last).
 *
 * Tableau: c = (0, 1/2, 1/2, 1), a21 = a32 = 1/2, a43 = 1, b = (1/6, 1/3, 1/3, 1/6). The
 * embedded solution b^ = (1/6, 1/3, 1/3, 0, 1/6) also uses k4 = f(t + h, y_new) and meets the
 * four order-3 conditions (sum b^ = 1, b^.c = 1/2, b^.c^2 = 1/3, b^.A c = 1/6), so the local
 * error of the order-3 solution is y_new - y^ = h/6 (k3 - k4); the step goes on with the
 * order-4 solution (local extrapolation, as Dormand-Prince does with its fifth order). */
#include <math.h>
#include "rk4.h"

void rk4_stage_state(StepWork *w, const double *y, double h, int s, double *ys)
{
    const int n = w->n;
    double (*k)[RK_MAX_N] = w->k;
    switch (s) {
    case 1:
        for (int i = 0; i < n; i++) ys[i] = y[i] + 0.5 * h * k[0][i];
        break;
    case 2:
        for (int i = 0; i < n; i++) ys[i] = y[i] + 0.5 * h * k[1][i];
        break;
    case 3:
        for (int i = 0; i < n; i++) ys[i] = y[i] + h * k[2][i];
        break;
    default:
        for (int i = 0; i < n; i++)
            w->y_new[i] = y[i] + h * ((k[0][i] + k[3][i]) / 6.0 + (k[1][i] + k[2][i]) / 3.0);
        for (int i = 0; i < n; i++) ys[i] = w->y_new[i];
        break;
    }
}

double rk4_stage_time(double t, double h, int s)
{
    return s < 3 ? t + 0.5 * h : t + h;
}

double rk4_error(const StepWork *w, const double *y, double h, double rtol, const double *atol)
{
    const int n = w->n;
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        double e = h / 6.0 * (w->k[3][i] - w->k[RK_LAST][i]);
        double scale = atol[i] + rtol * fmax(fabs(y[i]), fabs(w->y_new[i]));
        sum += (e / scale) * (e / scale);
    }
    return sqrt(sum / n);
}

double rk4_dense_component(const StepWork *w, const double *y_old, double h, int i,
                           double theta)
{
    double ydiff = w->y_new[i] - y_old[i];
    double bspl = h * w->k[0][i] - ydiff;
    double c3 = ydiff - h * w->k[RK_LAST][i] - bspl;
    return y_old[i] + theta * (ydiff + (1.0 - theta) * (bspl + theta * c3));
}

void rk4_dense(const StepWork *w, const double *y_old, double h, double theta, double *y)
{
    for (int i = 0; i < w->n; i++) y[i] = rk4_dense_component(w, y_old, h, i, theta);
}

/* The same method and step-size control on a harmonic oscillator x'' = -w^2 x (a test of the
 * integrator alone; declared in simulator.h for the tests). */
static int osc_rhs(double omega, const double *y, double *dy)
{
    dy[0] = y[1];
    dy[1] = -omega * omega * y[0];
    return 0;
}

int rk4_oscillator(double omega, double t_end, double rtol, double atol, double *x_end,
                   double *v_end, long *n_rhs)
{
    StepWork w;
    double y[2] = {1.0, 0.0}, ys[2], at[2] = {atol, atol}, t = 0.0, h = 1e-3;
    w.n = 2;
    osc_rhs(omega, y, w.k[0]);
    *n_rhs = 1;
    while (t < t_end) {
        if (t + h > t_end) h = t_end - t;
        for (int s = 1; s <= RK_LAST; s++) {
            rk4_stage_state(&w, y, h, s, ys);
            osc_rhs(omega, ys, w.k[s]);
        }
        *n_rhs += RK_LAST;
        double err = rk4_error(&w, y, h, rtol, at);
        if (err <= 1.0) {
            t += h;
            y[0] = w.y_new[0];
            y[1] = w.y_new[1];
            w.k[0][0] = w.k[RK_LAST][0];
            w.k[0][1] = w.k[RK_LAST][1];
            h *= fmin(5.0, fmax(0.2, 0.9 * pow(fmax(err, 1e-10), -0.25)));
        } else {
            h *= fmax(0.2, 0.9 * pow(err, -0.25));
        }
    }
    *x_end = y[0];
    *v_end = y[1];
    return 0;
}
