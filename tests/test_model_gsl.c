/* Independent reference of the Louge (2003) flow model built on GSL, and its
 * comparison with granflow.h.
 *
 * M. Y. Louge, "Model for dense granular flows down bumpy inclines",
 * Phys. Rev. E 67, 061303 (2003); equation numbers (1)-(56) are the paper's.
 * Dimensionless: d = 1, g = 1; angles in radians.
 *
 * The reference below was written from the paper and the modelling decisions
 * of issue 3 only; it shares no code with the implementation in granflow.h.
 *
 *   closed-form constants  (10) (24)-(26) (29) (31) (44)-(47) (52)-(53) in
 *                          quadruple precision (__float128, or long double
 *                          where that is IEEE quad; see QEPS): near the
 *                          limiting angles Eqs. (25), (31), (45) cancel, and
 *                          double would lose log10(1/distance) digits;
 *   Bessel functions       gsl_sf_bessel_J0/J1/Y0/Y1/I0/I1 (the _e forms,
 *                          whose error estimates feed the bounds below);
 *   roots                  gsl_root_fsolver_brent: lambda0 (34), b (51),
 *                          h_min (h = ell + b(h)), h'_stop (56), and the
 *                          inverse of nu^2 g12(nu) = y (21);
 *   quadrature             gsl_integration_qag (Gauss-Kronrod 61) of Eq. (20)
 *                          layer by layer from u = 0 at the base, and of u
 *                          itself for the depth average (nested qag; no
 *                          closed form of any integral is used).
 *
 * Modelling decisions (issue 3), as implemented here:
 *   - nu-bar in (21) is nu_core in every layer; Xi-bar_core of (32) is
 *     Xi_core (w and dw/ds continuous at s = ell);
 *   - du/dz = (4/a1) Xi w with the layer's Xi: Xi_b (10 with eta_b) in the
 *     basal layer, Xi_core in the core, tan(alpha) (eta = 0) at the surface;
 *   - the root of (51) is the largest x = m(h-b) below X = m h: the scan
 *     starts at x = X, where F(x) = J0(X)Y1(x) - Y0(X)J1(x) = -2/(pi X) < 0,
 *     and walks down in steps <= 0.5 (the zeros of a cylinder function of
 *     order 1 are more than pi apart, so none is skipped) to the first sign
 *     change; b -> h as X -> j01, i.e. b -> h_stop as h -> h_stop;
 *   - w1 = W Y0(X)/D, w2 = -W J0(X)/D, D = Y0(X)J0(x) - J0(X)Y0(x),
 *     W = w_core(h-b): no 0/0 when Y0(X) = 0;
 *   - h_min solves g(h) = (h - b(h)) - ell = x(h)/m - ell = 0, bracketed by
 *     [h_stop, h_stop + n ell] (g(h_stop) = -ell);
 *   - beta = (ubar/sqrt(h))/(h/h_stop), ubar_ratio = ubar/h^1.5;
 *   - flux errors from (35): (a2/(2 a3))/ell^2 and (a2/(2 a3))/(h-b)^2.
 *
 * Pass rule (derived, not tuned).  For a field f with reference value r,
 *     |f_lib - r| <= (1e-12 + E_ref) max(|r|, scale)
 * 1e-12 is the accuracy the library claims (issue 3); E_ref is the
 * reference's own relative error estimate at that point, so that if the
 * library is within its claim and the reference within E_ref the rule holds
 * by the triangle inequality.  scale is 0 (pure relative) except for values
 * that vanish by construction (u and w at z = 0, eta = 0 in the surface
 * layer), where it is the layer's magnitude (u_b, w(b)).  E_ref is
 *   constants:  e_c = 4 u + 64 QEPS (1 + kappa), u = 2^-53, kappa the
 *               cancellation factor of (25)/(31)/(45) at this alpha; the 4 u
 *               are the final rounding to double and GSL's j01 and
 *               lambda0 (both within 1 ulp); with quad the second term is
 *               < 1e-25 on the validation set;
 *   b:          first-order root bound: (GSL error estimates of J0(X), Y0(X),
 *               J1(x), Y1(x) + rounding of F)/|F'(x)|, + the rounding of the
 *               argument x = X - delta (u x), + the final Brent bracket,
 *               divided by m b; + the sensitivity of b to the rounding of
 *               m to double (|X(1 - x'(X)) - delta|/delta * 2u);
 *   h - b:      the same for x/m;
 *   h_min:      the error of g divided by g'(h) = x'(X), + the bracket;
 *   velocities, depth averages, profiles: 4 (e_b + e_hb) + 2 e_q + e_c,
 *               e_q the largest relative error estimate GSL's qag returned
 *               for any (inner or outer) integral of that flow (>= 50 u,
 *               GSL's floor), the factor 4 covering |d ln u/d ln b| <= 2
 *               (u_b ~ b^2) for both b and h - b;
 *   nu:         1/2 the relative error of y (|d ln nu/d ln y| <= 1/2) +
 *               the Brent bracket + 4 u.
 * On the validation set E_ref stays below 2e-13 (printed at the end);
 * spot checks against mpmath at 30 digits (see the report of issue 3) found
 * the reference's actual errors 10-100x below E_ref.
 *
 * Assertions are per data set (gf_test.h): one GF_CHECK per field over all
 * flows, one per status rule, one per paper number.
 */
#define GRANFLOW_IMPLEMENTATION
#include "granflow.h"

#include "gf_test.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_bessel.h>

#define U53 0x1p-53 /* unit roundoff of double */
#define D_INF ((double)INFINITY)
#define D_NAN ((double)NAN)
#define LIB_TOL 1e-12 /* the library's claim (issue 3) */
#define QAG_REL 1.2e-14 /* GSL refuses epsrel < 50 DBL_EPSILON = 1.11e-14 */
#define ROOT_REL 1e-15

/* ------------------------------------------------------------------------ */
/* Quadruple precision for the closed-form constants                         */
/* ------------------------------------------------------------------------ */
#if defined(__SIZEOF_FLOAT128__) && (defined(__GNUC__) || defined(__clang__))
__extension__ typedef __float128 qr;
#define QEPS 0x1p-112
#else
typedef long double qr; /* IEEE quad on AArch64 Linux; x87 80-bit elsewhere */
#define QEPS ((double)LDBL_EPSILON)
#endif

static qr q_sqrt(qr a)
{
    qr y;
    int i;
    if (a <= 0) return 0;
    y = (qr)sqrt((double)a);
    for (i = 0; i < 3; i++) y = (y + a / y) / 2;
    return y;
}

/* sin and cos for 0 <= x <= 1.6 by their Taylor series (terms < 1e-40
 * after 40 of them; the alternating sums lose < 2 bits for x <= 1.6). */
static void q_sincos(qr x, qr *s, qr *c)
{
    qr x2 = x * x, ts = x, tc = 1, ss = x, cc = 1;
    int k;
    for (k = 1; k < 40; k++) {
        ts *= -x2 / (qr)((2 * k) * (2 * k + 1));
        tc *= -x2 / (qr)((2 * k - 1) * (2 * k));
        ss += ts;
        cc += tc;
    }
    *s = ss;
    *c = cc;
}

static qr q_tan(qr x)
{
    qr s, c;
    q_sincos(x, &s, &c);
    return s / c;
}

/* atan(T) for T >= 0 by Newton on tan from the double atan. */
static qr q_atan(qr T)
{
    qr a = (qr)atan((double)T), s, c;
    int i;
    for (i = 0; i < 3; i++) {
        q_sincos(a, &s, &c);
        a -= c * (s - T * c); /* (tan a - T) cos^2 a */
    }
    return a;
}

static qr q_pi(void) { return (qr)3.141592653589793 + (qr)1.2246467991473532e-16; }

/* ------------------------------------------------------------------------ */
/* GSL wrappers: statuses counted, error estimates returned                  */
/* ------------------------------------------------------------------------ */
static long g_gsl_fail = 0;    /* GSL calls that did not return GSL_SUCCESS */
static char g_gsl_first[160];  /* the first of them                          */

static void gsl_failed(const char *what, int status, double x)
{
    if (g_gsl_fail++ == 0)
        snprintf(g_gsl_first, sizeof g_gsl_first, "%s(%.17g): %s", what, x,
                 gsl_strerror(status));
}

typedef int (*sf_e)(double, gsl_sf_result *);
static double sfe(sf_e fn, const char *name, double x, double *err)
{
    gsl_sf_result r;
    int st = fn(x, &r);
    if (st != GSL_SUCCESS) gsl_failed(name, st, x);
    if (err) *err = r.err;
    return r.val;
}
#define J0E(x, e) sfe(gsl_sf_bessel_J0_e, "J0", (x), (e))
#define J1E(x, e) sfe(gsl_sf_bessel_J1_e, "J1", (x), (e))
#define Y0E(x, e) sfe(gsl_sf_bessel_Y0_e, "Y0", (x), (e))
#define Y1E(x, e) sfe(gsl_sf_bessel_Y1_e, "Y1", (x), (e))
#define I0E(x, e) sfe(gsl_sf_bessel_I0_e, "I0", (x), (e))
#define I1E(x, e) sfe(gsl_sf_bessel_I1_e, "I1", (x), (e))

/* Brent (gsl_root_fsolver_brent) on [lo, hi], f(lo) f(hi) <= 0, to a
 * bracket of relative width ROOT_REL (or collapsed).  *width = final
 * bracket width.  Returns 0 on success. */
static int ref_brent(double (*fn)(double, void *), void *p, double lo, double hi,
                     double *root, double *width)
{
    gsl_function F;
    gsl_root_fsolver *s;
    double flo, fhi;
    int st, it;
    F.function = fn;
    F.params = p;
    flo = fn(lo, p);
    fhi = fn(hi, p);
    if (flo == 0) { *root = lo; *width = 0; return 0; }
    if (fhi == 0) { *root = hi; *width = 0; return 0; }
    if ((flo < 0) == (fhi < 0) || isnan(flo) || isnan(fhi)) {
        gsl_failed("brent bracket", GSL_EINVAL, lo);
        *root = D_NAN;
        *width = D_NAN;
        return 1;
    }
    s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    st = gsl_root_fsolver_set(s, &F, lo, hi);
    if (st != GSL_SUCCESS) {
        gsl_failed("gsl_root_fsolver_set", st, lo);
        gsl_root_fsolver_free(s);
        return 1;
    }
    for (it = 0; it < 400; it++) {
        st = gsl_root_fsolver_iterate(s);
        if (st != GSL_SUCCESS) { gsl_failed("gsl_root_fsolver_iterate", st, lo); break; }
        lo = gsl_root_fsolver_x_lower(s);
        hi = gsl_root_fsolver_x_upper(s);
        if (lo == hi) break;
        st = gsl_root_test_interval(lo, hi, 0.0, ROOT_REL);
        if (st == GSL_SUCCESS) break;
        if (st != GSL_CONTINUE) { gsl_failed("gsl_root_test_interval", st, lo); break; }
    }
    if (it == 400) gsl_failed("brent: no convergence", GSL_EMAXITER, lo);
    *root = gsl_root_fsolver_root(s);
    *width = hi - lo;
    gsl_root_fsolver_free(s);
    return st == GSL_SUCCESS || lo == hi ? 0 : 1;
}

static gsl_integration_workspace *g_ws_outer, *g_ws_inner;
static double g_qrel; /* largest relative error estimate of qag since reset */

static double ref_qag(double (*fn)(double, void *), void *p, double a, double b,
                      gsl_integration_workspace *ws)
{
    gsl_function F;
    double r, e;
    int st;
    if (a == b) return 0.0;
    F.function = fn;
    F.params = p;
    st = gsl_integration_qag(&F, a, b, 0.0, QAG_REL, 1000, GSL_INTEG_GAUSS61, ws, &r, &e);
    if (st != GSL_SUCCESS) gsl_failed("gsl_integration_qag", st, a);
    if (r != 0 && e / fabs(r) > g_qrel) g_qrel = e / fabs(r);
    return r;
}

/* ------------------------------------------------------------------------ */
/* The reference model                                                       */
/* ------------------------------------------------------------------------ */
/* nu_f = 0.49, nu_c = 0.64 (Eqs. 12-13), 0.545 + 0.066 eta (29): exact
 * decimals in quad. */
#define QNUF ((qr)49 / 100)
#define QNUC ((qr)64 / 100)
static const double NUF = 0.49, NUC = 0.64;

typedef struct {
    char name[40];
    double mu, e, a1;       /* the material exactly as given to the library */
    qr a2, a3, P;           /* a2, a3 (16, 18), P = a1 a3                    */
    double a2d, a3d;
    double alpha_min, alpha_max, alpha_maxb; /* (24), (26), (47) rounded     */
} rmat;

static void ref_material(double mu, double e, double a1, const char *name, rmat *M)
{
    qr sp = q_sqrt(q_pi()), tmin, tmax, tmaxb;
    memset(M, 0, sizeof *M);
    snprintf(M->name, sizeof M->name, "%s", name);
    M->mu = mu;
    M->e = e;
    M->a1 = a1;
    M->a2 = 4 * (1 + 9 * q_pi() / 32) / sp;     /* (16) */
    M->a3 = 24 * (1 - (qr)e) / sp;              /* (18) */
    M->P = (qr)a1 * M->a3;
    M->a2d = (double)M->a2;
    M->a3d = (double)M->a3;
    tmin = (qr)mu / (1 + 4 * (qr)mu * (qr)mu / M->P); /* (24) */
    tmax = q_sqrt(M->P) / 4;                          /* (26) */
    tmaxb = M->P / (8 * (qr)mu);                      /* (47) */
    M->alpha_min = (double)q_atan(tmin);
    M->alpha_max = (double)q_atan(tmax);
    M->alpha_maxb = (double)q_atan(tmaxb);
}

/* (52) and (53): mu_E and e_eff from the limiting angles.  (52) is used in
 * the rationalised form 2 T t / (T + sqrt(T^2 - t^2)), algebraically equal
 * to 2 (T/t)(T - sqrt(T^2 - t^2)) without its cancellation. */
static void ref_from_limits(double amin, double amax, double a1, qr *mu, qr *e)
{
    qr t = q_tan((qr)amin), T = q_tan((qr)amax);
    *mu = 2 * T * t / (T + q_sqrt(T * T - t * t));
    *e = 1 - 2 * q_sqrt(q_pi()) * T * T / (3 * (qr)a1);
}

static double g_lambda0, g_I0l0, g_j01; /* lambda0 (34), I0(lambda0), j01 */

static double lambda_fn(double l, void *p)
{
    (void)p;
    return I0E(l, NULL) - 2.0 * l * I1E(l, NULL);
}

typedef struct {
    const rmat *M;
    double alpha, h;
    int status;
    /* constants of alpha */
    double t, ca;
    double eta_core, xi_core, nu_core, k, ell, m, eta_b, xi_b, h_stop, h_min;
    double flux_error_surface;
    double Cw, w_surf, cb, cc, cs; /* w = Cw sqrt(s); du/dz = c_layer w       */
    double yb, yc, ys;             /* y = y_layer s / w^2 in (21)             */
    double e_c, e_hmin;
    int have_hmin;
    /* flow of depth h */
    double X, x, delta, b, hb, J0X, Y0X, W, w1, w2;
    double u_b, u_ell, u_surface, ubar, ubar_ratio, beta, flow_rate, flux_error_basal;
    double e_b, e_hb, e_q, e_flow;
} rflow;

/* Constants of (M, alpha), alpha_min < alpha < alpha_maxb (basal ones) and
 * alpha < alpha_max (core and surface ones).  Returns 2 (ESTOPS) for
 * alpha <= alpha_min, 3 when alpha >= alpha_max (basal constants still set
 * when eta_b >= 0), 0 otherwise. */
static int ref_constants(const rmat *M, double alpha, rflow *f)
{
    qr s, c, t, mu = (qr)M->mu, P = M->P, a1 = (qr)M->a1, a2 = M->a2, a3 = M->a3;
    qr N, K, A, B, eta, xi, nu, g12, k2, m2, etab, xib, Cw, kappa;
    int st = 0;
    memset(f, 0, sizeof *f);
    f->M = M;
    f->alpha = alpha;
    f->eta_core = f->xi_core = f->nu_core = f->k = f->ell = f->m = f->eta_b = D_NAN;
    f->xi_b = f->h_stop = f->h_min = f->flux_error_surface = D_NAN;
    q_sincos((qr)alpha, &s, &c);
    t = s / c;
    f->t = (double)t;
    f->ca = (double)c;
    /* N = 4 mu^2 t m^2/(a3/2a2) (45); N > 0 iff tan alpha > tan alpha_min (24) */
    N = t * (4 * mu * mu + P) - P * mu;
    /* K = 2 a1 a2 k^2 (31); K > 0 iff tan alpha < tan alpha_max (26) */
    K = P - 16 * t * t;
    if (N <= 0) return 2;
    kappa = (t * (4 * mu * mu + P) + P * mu) / N;
    if (K > 0) {
        qr kk = (P + 16 * t * t) / K;
        if (kk > kappa) kappa = kk;
    }
    f->e_c = 4 * U53 + 64 * QEPS * (1 + (double)kappa);
    /* basal flow (44), (45), (46), Xi_b from (10) */
    etab = mu / t - 8 * mu * mu / P;
    m2 = (a3 / (2 * a2)) * N / (4 * mu * mu * t);
    /* set for every alpha > alpha_min (m^2 > 0 there); the caller decides
     * from alpha_maxb whether they describe a basal flow (eta_b >= 0) */
    xib = (1 - etab) * t / (1 - etab * t / mu);
    f->eta_b = (double)etab;
    f->xi_b = (double)xib;
    f->m = (double)q_sqrt(m2);
    f->h_stop = g_j01 / f->m;
    f->cb = (double)(4 * xib / a1);
    if (K <= 0) { st = 3; return st; }
    /* core (25) as mu^2 K/(P t^2 (A + B)): (A - B)(A + B) = mu^2 K/(P t^2),
     * A = mu (1/t - 8 mu/P), B = (4 mu/sqrt(P)) sqrt(1 - mu/t + 4 mu^2/P)
     * and 1 - mu/t + 4 mu^2/P = N/(t P). */
    A = mu * (1 / t - 8 * mu / P);
    B = 4 * mu / q_sqrt(P) * q_sqrt(N / (t * P));
    eta = mu * mu * K / (P * t * t * (A + B));
    xi = (1 - eta) * t / (1 - eta * t / mu);      /* (10) */
    nu = (qr)545 / 1000 + (qr)66 / 1000 * eta;    /* (29) */
    g12 = (2 - QNUF) * (QNUC - QNUF) / (2 * (1 - QNUF) * (1 - QNUF) * (1 - QNUF) * (QNUC - nu));
    Cw = 2 * q_sqrt(xi * s / (P * nu * g12));    /* (27) */
    k2 = K / (2 * a1 * a2);                       /* (31) */
    f->eta_core = (double)eta;
    f->xi_core = (double)xi;
    f->nu_core = (double)nu;
    f->k = (double)q_sqrt(k2);
    f->ell = (double)((qr)g_lambda0 / q_sqrt(k2)); /* (33) */
    f->flux_error_surface = (double)(a2 / (2 * a3) * k2 / ((qr)g_lambda0 * (qr)g_lambda0));
    f->Cw = (double)Cw;
    /* (32): w_surf I0(lambda0) = w_core(ell) = Cw sqrt(ell) */
    f->w_surf = (double)(Cw * q_sqrt((qr)g_lambda0 / q_sqrt(k2))) / g_I0l0;
    f->cc = (double)(4 * xi / a1);
    f->cs = (double)(4 * t / a1);
    /* (21) with nu-bar = nu_core: nu^2 g12 = nu_core cos(1 - eta t/mu) s/(4 w^2) */
    f->yc = (double)(nu * c * (1 - eta * t / mu) / 4);
    f->ys = (double)(nu * c / 4);
    f->yb = (double)(nu * c * (1 - etab * t / mu) / 4);
    return 0;
}

/* --- Eq. (51): b ------------------------------------------------------------ */
typedef struct { double X, J0X, Y0X; int in_delta; } bctx;

static double b_fn(double v, void *p)
{
    const bctx *c = (const bctx *)p;
    double x = c->in_delta ? c->X - v : v;
    return c->J0X * Y1E(x, NULL) - c->Y0X * J1E(x, NULL);
}

/* Solves (51) at X = m h > j01; sets x = m(h-b), delta = m b and their
 * first-order error bounds (absolute, in x units) *ex; *xprime = dx/dX.
 * Returns 0 on success. */
static int ref_basal_root(double X, double *x, double *delta, double *ex, double *xprime)
{
    bctx c;
    double xh = X, xl, fl, r, wdt, eJ0X, eY0X, eJ1, eY1, J1x, Y1x, J0x, Y0x, J1X, Y1X;
    double F_x, F_X, dF;
    c.X = X;
    c.J0X = J0E(X, &eJ0X);
    c.Y0X = Y0E(X, &eY0X);
    c.in_delta = 0;
    for (;;) {
        xl = xh - 0.5;
        if (xl < 0.5 * xh) xl = 0.5 * xh;
        if (xl < 1e-280) return 1;
        fl = b_fn(xl, &c);
        if (fl >= 0) break;
        xh = xl;
    }
    if (xh >= 0.5 * X) { /* root near X: solve for delta = X - x */
        c.in_delta = 1;
        if (ref_brent(b_fn, &c, X - xh, X - xl, &r, &wdt)) return 1;
        *delta = r;
        *x = X - r;
    } else {
        if (ref_brent(b_fn, &c, xl, xh, &r, &wdt)) return 1;
        *x = r;
        *delta = X - r;
    }
    J1x = J1E(*x, &eJ1);
    Y1x = Y1E(*x, &eY1);
    J0x = J0E(*x, NULL);
    Y0x = Y0E(*x, NULL);
    J1X = J1E(X, NULL);
    Y1X = Y1E(X, NULL);
    F_x = c.J0X * (Y0x - Y1x / *x) - c.Y0X * (J0x - J1x / *x); /* J1' = J0 - J1/x */
    F_X = -J1X * Y1x + Y1X * J1x;                                /* J0' = -J1      */
    dF = fabs(Y1x) * eJ0X + fabs(c.J0X) * eY1 + fabs(J1x) * eY0X + fabs(c.Y0X) * eJ1 +
         4 * U53 * (fabs(c.J0X * Y1x) + fabs(c.Y0X * J1x));
    *ex = dF / fabs(F_x) + wdt + (c.in_delta ? U53 * *x : U53 * *delta);
    *xprime = -F_X / F_x;
    return 0;
}

/* b(h) for the flow constants in f (h > h_stop), sets X, x, delta, b, hb and
 * their error estimates.  Returns 0 on success. */
static int ref_b(rflow *f, double h)
{
    double ex, xp, sens;
    f->X = f->m * h;
    if (!(f->X > g_j01)) { /* at or below h_stop: b = h (decision) */
        f->x = 0; f->delta = f->X; f->b = h; f->hb = 0; f->e_b = f->e_hb = 0;
        return 0;
    }
    if (ref_basal_root(f->X, &f->x, &f->delta, &ex, &xp)) return 1;
    f->b = f->delta / f->m;
    f->hb = f->x / f->m;
    /* b = delta/m, delta = X - x(X), X = m h: d ln b/d ln m = X (1 - x')/delta - 1 */
    sens = fabs(f->X * (1 - xp) - f->delta) / f->delta;
    f->e_b = ex / f->delta + sens * 2 * U53 + 2 * U53;
    f->e_hb = ex / f->x + fabs(f->X * xp - f->x) / f->x * 2 * U53 + 2 * U53;
    return 0;
}

/* g(h) = (h - b(h)) - ell for h_min */
static double hmin_fn(double h, void *p)
{
    rflow *f = (rflow *)p;
    rflow tmp = *f;
    if (!(h * f->m > g_j01)) return -f->ell;
    if (ref_b(&tmp, h)) return D_NAN;
    return tmp.hb - f->ell;
}

static int ref_hmin(rflow *f)
{
    double lo = f->h_stop, hi = f->h_stop + f->ell, r, wdt, ex, xp;
    int n = 0;
    while (hmin_fn(hi, f) <= 0) {
        lo = hi;
        hi += f->ell;
        if (++n > 1000) return 1;
    }
    if (ref_brent(hmin_fn, f, lo, hi, &r, &wdt)) return 1;
    f->h_min = r;
    ref_basal_root(f->m * r, &f->x, &f->delta, &ex, &xp);
    /* |g error| <= ex/m + ell 2u + (h-b) 2u; g' = x'(X) */
    f->e_hmin = (ex / f->m + 4 * U53 * f->ell) / (fabs(xp) * r) + wdt / r + 2 * U53;
    f->have_hmin = 1;
    return 0;
}

/* --- the velocity profile (20) ---------------------------------------- */
/* Basal layer, z in [0, b]: w = w1 J0(X - m z) + w2 Y0(X - m z); at z = 0
 * the two products cancel exactly (w = 0). */
static double ref_w_basal(const rflow *f, double z)
{
    double a = f->X - f->m * z;
    return f->w1 * J0E(a, NULL) + f->w2 * Y0E(a, NULL);
}
static double fb_fn(double z, void *p) { const rflow *f = (const rflow *)p; return f->cb * ref_w_basal(f, z); }
static double fc_fn(double s, void *p) { const rflow *f = (const rflow *)p; return f->cc * f->Cw * sqrt(s); }
static double fs_fn(double s, void *p)
{
    const rflow *f = (const rflow *)p;
    return f->cs * f->w_surf * I0E(f->k * s, NULL);
}
/* u at height z in the basal layer, at depth s in the core and surface */
static double ub_at(const rflow *f, double z) { return ref_qag(fb_fn, (void *)f, 0.0, z, g_ws_inner); }
static double uc_at(const rflow *f, double s) { return f->u_b + ref_qag(fc_fn, (void *)f, s, f->hb, g_ws_inner); }
static double us_at(const rflow *f, double s) { return f->u_ell + ref_qag(fs_fn, (void *)f, s, f->ell, g_ws_inner); }
static double ub_fn(double z, void *p) { return ub_at((const rflow *)p, z); }
static double uc_fn(double s, void *p) { return uc_at((const rflow *)p, s); }
static double us_fn(double s, void *p) { return us_at((const rflow *)p, s); }

/* The flow of depth h: b, w1, w2, u_b, u_ell, u_surface and the depth
 * integrals.  f holds the constants of alpha (and h_min).  Status as
 * gf_flow_solve. */
static int ref_flow(rflow *f, double h)
{
    double D, Ib, Ic, Is;
    f->h = h;
    f->b = f->u_b = f->u_ell = f->u_surface = f->ubar = f->ubar_ratio = D_NAN;
    f->beta = f->flow_rate = f->flux_error_basal = f->hb = D_NAN;
    if (h <= f->h_stop) return f->status = GF_ESTOPS;
    if (ref_b(f, h)) return f->status = GF_ENOCONV;
    if (h <= f->h_min) return f->status = GF_ESHALLOW;
    f->J0X = J0E(f->X, NULL);
    f->Y0X = Y0E(f->X, NULL);
    D = f->Y0X * J0E(f->x, NULL) - f->J0X * Y0E(f->x, NULL);
    f->W = f->Cw * sqrt(f->hb);
    f->w1 = f->W * f->Y0X / D;  /* (49), common denominator: no 0/0 */
    f->w2 = -f->W * f->J0X / D; /* (50) */
    g_qrel = 0;
    f->u_b = ub_at(f, f->b);
    f->u_ell = uc_at(f, f->ell);
    f->u_surface = us_at(f, 0.0);
    Ib = ref_qag(ub_fn, f, 0.0, f->b, g_ws_outer);
    Ic = ref_qag(uc_fn, f, f->ell, f->hb, g_ws_outer);
    Is = ref_qag(us_fn, f, 0.0, f->ell, g_ws_outer);
    f->flow_rate = Ib + Ic + Is;
    f->ubar = f->flow_rate / h;
    f->ubar_ratio = f->ubar / pow(h, 1.5);
    f->beta = (f->ubar / sqrt(h)) / (h / f->h_stop);
    f->flux_error_basal = f->M->a2d / (2 * f->M->a3d) / (f->hb * f->hb);
    f->e_q = 2 * g_qrel; /* inner + outer */
    f->e_flow = 4 * (f->e_b + f->e_hb) + f->e_q + f->e_c + 4 * U53;
    return f->status = GF_OK;
}

/* Constants, h_min, and the flow of depth h. */
static int ref_solve(const rmat *M, double alpha, double h, rflow *f)
{
    int st = ref_constants(M, alpha, f);
    if (st) { f->h = h; return f->status = st; }
    if (ref_hmin(f)) return f->status = GF_ENOCONV;
    return ref_flow(f, h);
}

/* --- Eq. (21) inverted ----------------------------------------------------- */
typedef struct { double y; } nuctx;
static double nu1_fn(double nu, void *p) /* (12): nu^2 (2-nu) - 2 y (1-nu)^3 */
{
    double y = ((const nuctx *)p)->y, q = 1 - nu;
    return nu * nu * (2 - nu) - 2 * y * q * q * q;
}
static double nu2_fn(double nu, void *p) /* (13), cleared of its pole */
{
    double y = ((const nuctx *)p)->y, q = 1 - NUF;
    return nu * nu * (2 - NUF) * (NUC - NUF) - 2 * y * q * q * q * (NUC - nu);
}
static double ref_nu(double y, double *err)
{
    nuctx c;
    double yf = NUF * NUF * (2 - NUF) / (2 * (1 - NUF) * (1 - NUF) * (1 - NUF)), r, w;
    *err = 4 * U53;
    if (y == 0) return 0;
    if (isinf(y)) return NUC;
    c.y = y;
    if (y <= yf) ref_brent(nu1_fn, &c, 0.0, NUF, &r, &w);
    else ref_brent(nu2_fn, &c, NUF, NUC, &r, &w);
    *err += w / r;
    return r;
}

typedef struct { double u, w, nu, nu_smooth, eta; int layer; double e_u, e_w, e_nu, e_nus; } rpoint;

static void ref_at(const rflow *f, double z, rpoint *o)
{
    double s = f->h - z, y, ys, en;
    if (z < f->b) {
        o->layer = GF_LAYER_BASAL;
        o->u = ub_at(f, z);
        o->w = ref_w_basal(f, z);
        o->eta = f->eta_b;
        y = f->yb * s / (o->w * o->w);
    } else if (z <= f->h - f->ell) {
        o->layer = GF_LAYER_CORE;
        o->u = uc_at(f, s);
        o->w = f->Cw * sqrt(s);
        o->eta = f->eta_core;
        y = f->yc * s / (o->w * o->w);
    } else {
        o->layer = GF_LAYER_SURFACE;
        o->u = us_at(f, s);
        o->w = f->w_surf * I0E(f->k * s, NULL);
        o->eta = 0.0;
        y = f->ys * s / (o->w * o->w);
    }
    ys = f->yc * s / (o->w * o->w);
    o->e_u = f->e_flow;
    o->e_w = f->e_flow;
    o->nu = ref_nu(y, &en);
    o->e_nu = en + 0.5 * (2 * f->e_flow);
    o->nu_smooth = ref_nu(ys, &en);
    o->e_nus = en + 0.5 * (2 * f->e_flow);
}
