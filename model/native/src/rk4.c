/* Classical Runge-Kutta 4 with an embedded order-3 estimate (first same as last), and its
 * exponential form for one stiff linear part.
 *
 * Tableau: c = (0, 1/2, 1/2, 1), a21 = a32 = 1/2, a43 = 1, b = (1/6, 1/3, 1/3, 1/6). The
 * embedded solution b^ = (1/6, 1/3, 1/3, 0, 1/6) also uses k4 = f(t + h, y_new) and meets the
 * four order-3 conditions (sum b^ = 1, b^.c = 1/2, b^.c^2 = 1/3, b^.A c = 1/6), so the local
 * error of the order-3 solution is y_new - y^ = h/6 (k3 - k4); the step goes on with the
 * order-4 solution (local extrapolation, as Dormand-Prince does with its fifth order).
 *
 * With a linear part L = lam P (rk4.h, ExactPart; frozen over the step) the step is Cox and
 * Matthews' exponential RK4 (ETDRK4, J. Comput. Phys. 176, 2002) on y' = L y + N(y),
 * N = f - L y, an exact rewrite of y' = f for any L, so the method keeps classical order 4:
 *   a = e^{hL/2} y + (h/2) phi1(hL/2) N(y)
 *   b = e^{hL/2} y + (h/2) phi1(hL/2) N(a)
 *   c = e^{hL/2} a + (h/2) phi1(hL/2) (2 N(b) - N(y))
 *   y_new = e^{hL} y + h [f1(hL) N(y) + 2 f2(hL) (N(a) + N(b)) + f3(hL) N(c)]
 * with f1 = phi1 - 3 phi2 + 4 phi3, f2 = phi2 - 2 phi3, f3 = -phi2 + 4 phi3 (each 1/6 at 0), and
 * the estimate h f3(hL) (N(c) - N(y_new)). P is a projector (P^2 = P), so g(hL) = g(0) +
 * (g(h lam) - g(0)) P: each formula is the RK4 one plus a correction along dir (with N's
 * projections left . N = left . f - lam left . (y - y_n): exact_correction). At lam = 0 they are RK4's, and the code
 * takes RK4's own lines (the same numbers bit for bit). The linear part is the overdamped mode
 * of the luffing drive's damper (about -350 1/s at drive damping 0.2), which set the explicit
 * step (fastmode.c; docs/model.md, section 7). */
#include <math.h>
#include "rk4.h"

/* psi_k(z) = phi_k(z) - 1/k! (phi_k(z) = sum z^m / (m + k)!) for k = 1, 2, 3; z <= 0. */
static void psi123(double z, double *p1, double *p2, double *p3)
{
    if (fabs(z) < 0.5) { /* series: the closed forms cancel here */
        double s1 = 0.0, s2 = 0.0, s3 = 0.0, term = 1.0;
        double f1 = 1.0, f2 = 2.0, f3 = 6.0; /* (m + k)! at m = 0 */
        for (int m = 1; m <= 18; m++) {
            term *= z;
            f1 *= m + 1;
            f2 *= m + 2;
            f3 *= m + 3;
            s1 += term / f1;
            s2 += term / f2;
            s3 += term / f3;
        }
        *p1 = s1;
        *p2 = s2;
        *p3 = s3;
        return;
    }
    double phi1 = expm1(z) / z, phi2 = (phi1 - 1.0) / z, phi3 = (phi2 - 0.5) / z;
    *p1 = phi1 - 1.0;
    *p2 = phi2 - 0.5;
    *p3 = phi3 - 1.0 / 6.0;
}

void rk4_clear_exact_part(StepWork *w)
{
    w->x.lam = 0.0;
}

void rk4_set_exact_part(StepWork *w, double lam, const double *dir, const double *left)
{
    ExactPart *x = &w->x;
    x->lam = 0.0;
    if (!(lam < 0.0) || !isfinite(lam)) return;
    for (int i = 0; i < w->n; i++) {
        if (!isfinite(dir[i]) || !isfinite(left[i])) return;
        x->dir[i] = dir[i];
        x->left[i] = left[i];
    }
    x->lam = lam;
}

static double left_dot(const ExactPart *x, const double *v, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += x->left[i] * v[i];
    return s;
}

/* left . (v - y), summed from the differences: the stages' projections from the step's start */
static double left_dot_from(const ExactPart *x, const double *v, const double *y, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += x->left[i] * (v[i] - y[i]);
    return s;
}

void rk4_set_step(StepWork *w, double h)
{
    ExactPart *x = &w->x;
    if (x->lam == 0.0) return;
    double z = h * x->lam, p1h, p2h, p3h, p1, p2, p3;
    psi123(0.5 * z, &p1h, &p2h, &p3h);
    psi123(z, &p1, &p2, &p3);
    x->z = z;
    x->a1 = 0.5 * z * p1h;          /* e^{z/2} - 1 - z/2 */
    x->e2m1 = 0.5 * z * (1.0 + p1h); /* e^{z/2} - 1 */
    x->qc = 0.5 * h * p1h;           /* (h/2) (phi1(z/2) - 1) */
    x->e1m1 = z * (1.0 + p1);        /* e^z - 1 */
    x->g1 = h * (p1 - 3.0 * p2 + 4.0 * p3); /* h (f1 - 1/6) */
    x->g2 = h * (p2 - 2.0 * p3);
    x->g3 = h * (-p2 + 4.0 * p3);
}

/* The correction along dir that the exponential form adds to RK4's stage s. The linear part
 * acts on the state's deviation from the step's start y_n (y' = L (y - y_n) + N, N = f -
 * L (y - y_n): as exact a rewrite as L y + (f - L y)), so yj[s] = left . (stage s - y_n),
 * yj[0] = 0, and the projection of each N(.) is left . k[.] - lam yj[.]. Projections of the
 * whole state would cancel: at rest (f = 0) the step moved the state by the rounding of left .
 * y (1.8e-9 rad/s on a crane standing still). */
static double exact_correction(StepWork *w, const double *y, int s)
{
    const ExactPart *x = &w->x;
    const int n = w->n;
    const double lam = x->lam, z = x->z, *yj = w->yj;
    if (s == 1) w->yj[0] = 0.0;
    double y0 = yj[0], n0 = left_dot(x, w->k[0], n) - lam * y0;
    switch (s) {
    case 1:
        return x->a1 * y0 + x->qc * n0;
    case 2:
        return x->e2m1 * y0 - 0.5 * z * yj[1] + x->qc * (left_dot(x, w->k[1], n) - lam * yj[1]);
    case 3: {
        double n2 = left_dot(x, w->k[2], n) - lam * yj[2];
        return x->e2m1 * yj[1] - 0.5 * z * (2.0 * yj[2] - y0) + x->qc * (2.0 * n2 - n0);
    }
    default: {
        double n1 = left_dot(x, w->k[1], n) - lam * yj[1];
        double n2 = left_dot(x, w->k[2], n) - lam * yj[2];
        double n3 = left_dot(x, w->k[3], n) - lam * yj[3];
        return x->e1m1 * y0 - z * (y0 / 6.0 + (yj[1] + yj[2]) / 3.0 + yj[3] / 6.0) +
               x->g1 * n0 + 2.0 * x->g2 * (n1 + n2) + x->g3 * n3;
    }
    }
}

void rk4_stage_state(StepWork *w, const double *y, double h, int s, double *ys)
{
    const int n = w->n;
    double (*k)[RK_MAX_N] = w->k;
    const ExactPart *x = &w->x;
    if (x->lam == 0.0) {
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
        return;
    }
    double c = exact_correction(w, y, s);
    double *out = s < RK_LAST ? ys : w->y_new;
    switch (s) {
    case 1:
        for (int i = 0; i < n; i++) out[i] = y[i] + 0.5 * h * k[0][i] + c * x->dir[i];
        for (int i = 0; i < n; i++) w->ya[i] = out[i];
        break;
    case 2:
        for (int i = 0; i < n; i++) out[i] = y[i] + 0.5 * h * k[1][i] + c * x->dir[i];
        break;
    case 3:
        for (int i = 0; i < n; i++)
            out[i] = w->ya[i] + 0.5 * h * (2.0 * k[2][i] - k[0][i]) + c * x->dir[i];
        break;
    default:
        for (int i = 0; i < n; i++)
            out[i] = y[i] + h * ((k[0][i] + k[3][i]) / 6.0 + (k[1][i] + k[2][i]) / 3.0) +
                     c * x->dir[i];
        for (int i = 0; i < n; i++) ys[i] = out[i];
        break;
    }
    w->yj[s < RK_LAST ? s : RK_LAST] = left_dot_from(x, out, y, n);
}

double rk4_stage_time(double t, double h, int s)
{
    return s < 3 ? t + 0.5 * h : t + h;
}

double rk4_error(const StepWork *w, const double *y, double h, double rtol, const double *atol)
{
    const int n = w->n;
    const ExactPart *x = &w->x;
    double corr = 0.0; /* the exponential form's estimate adds this along dir */
    if (x->lam != 0.0) {
        double n3 = left_dot(x, w->k[3], n) - x->lam * w->yj[3];
        double n4 = left_dot(x, w->k[RK_LAST], n) - x->lam * w->yj[RK_LAST];
        corr = -x->z / 6.0 * (w->yj[3] - w->yj[RK_LAST]) + x->g3 * (n3 - n4);
    }
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
        double e = h / 6.0 * (w->k[3][i] - w->k[RK_LAST][i]);
        if (x->lam != 0.0) e += corr * x->dir[i];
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
    w.x.lam = 0.0;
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
