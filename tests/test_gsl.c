/* Differential tests of granflow against GSL (libgsl-dev).
 *
 *   Bessel J0 J1 Y0 Y1 I0 I1, e^-|x| I0, e^-|x| I1 : >= 10^6 points each
 *   gf_bessel_jy01 (its four outputs): >= 10^6 points each
 *   zeros of J0 and J1, s = 1..1000
 *   gf_root_brent / gf_root_newton vs gsl_root_fsolver_brent
 *   gf_quad_gauss_legendre vs gsl_integration_qag (GAUSS61)
 *
 * Pass rule for a special function (derived, not tuned):
 *     |granflow(x) - gsl.val| <= gsl.err + our_bound(x)
 * where gsl.err is GSL's own error estimate and our_bound is the accuracy the
 * header states: gf_test_jy_bound(x, gsl.val) for J/Y, 3 ulp of gsl.val for
 * I and scaled I.  If the true value t satisfies |gsl.val - t| <= gsl.err
 * and |granflow - t| <= our_bound, the rule holds by the triangle inequality,
 * so a failure means one of the two libraries is outside its claim; such
 * points are printed and have to be looked at in high precision (mpmath).
 *
 * Only points where GSL returns GSL_SUCCESS are compared.  GSL's I0 and I1
 * report GSL_EOVRFLW from x = log(DBL_MAX) - 1 = 708.78 (I0) and from
 * log(DBL_MAX) = 709.78 (I1), about 5 units before the true overflow at
 * 713.987 (I0(x) > DBL_MAX for x >= 0x1.64fe5304e83e5p+9, I1 for
 * x >= 0x1.64fe69ff9fec8p+9, both from mpmath at 40 digits; the true values
 * at the neighbouring doubles are 7e-14 and 1e-13 relative away from the
 * rounding threshold, far more than 3 ulp, so there is no ambiguous double).
 * On that gap GSL's overflow status does not mean "the answer is inf";
 * the test uses the scaled GSL functions there instead, see check_i_edge().
 */
#define GRANFLOW_IMPLEMENTATION
#include "granflow.h"

#include <float.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gf_test.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_bessel.h>

#define U53 0x1p-53 /* unit roundoff of double */
/* INFINITY and NAN are float; as double they do not trip -Wdouble-promotion */
#define D_INF ((double)INFINITY)
#define D_NAN ((double)NAN)

/* ------------------------------------------------------------------------ */
/* Deterministic PRNG: splitmix64                                           */
/* ------------------------------------------------------------------------ */

static uint64_t rng_state = 0x243F6A8885A308D3u;

static uint64_t rng_next(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

/* Each point set starts from its own seed, so that adding or changing one
 * set does not move the points of the others (the mpmath-checked points in
 * gsl_wrong[] below are tied to these sequences). */
static void rng_seed(uint64_t set) { rng_state = 0x243F6A8885A308D3u ^ (set * 0x9E3779B97F4A7C15u); }

/* uniform on [0, 1) */
static double rng_u01(void) { return (double)(rng_next() >> 11) * U53; }

/* log-uniform on [lo, hi] */
static double rng_log(double lo, double hi)
{
    return exp(log(lo) + rng_u01() * (log(hi) - log(lo)));
}

/* ------------------------------------------------------------------------ */
/* Point sets                                                                */
/* ------------------------------------------------------------------------ */

typedef struct {
    double *x;
    long n, cap;
} pointset;

static void ps_push(pointset *p, double x)
{
    if (p->n == p->cap) {
        long cap = p->cap ? 2 * p->cap : 1 << 16;
        double *nx = (double *)realloc(p->x, (size_t)cap * sizeof *nx);
        if (!nx) {
            printf("out of memory\n");
            exit(2);
        }
        p->x = nx;
        p->cap = cap;
    }
    p->x[p->n++] = x;
}

#define N_LOG 1000000L  /* log-uniform points over the whole range       */
#define N_NEG 100000L   /* negated log-uniform points (even/odd functions) */
#define ULP_STEPS 64    /* neighbouring doubles on each side of a point   */
#define N_NEAR 2000L    /* random points near each zero / breakpoint      */

/* x itself, ULP_STEPS neighbouring doubles on each side, and N_NEAR points
 * x (1 + d) with |d| log-uniform in [1e-15, 1e-2], random sign. */
static void ps_around(pointset *p, double x)
{
    double lo = x, hi = x;
    long i;
    int k;
    ps_push(p, x);
    for (k = 0; k < ULP_STEPS; k++) {
        lo = nextafter(lo, -D_INF);
        hi = nextafter(hi, D_INF);
        ps_push(p, lo);
        ps_push(p, hi);
    }
    for (i = 0; i < N_NEAR; i++) {
        double d = rng_log(1e-15, 1e-2);
        ps_push(p, (rng_next() & 1u) ? x * (1.0 + d) : x * (1.0 - d));
    }
}

static void ps_log(pointset *p, long n, double lo, double hi, int negate)
{
    long i;
    for (i = 0; i < n; i++) ps_push(p, negate ? -rng_log(lo, hi) : rng_log(lo, hi));
}

/* Implementation breakpoints (from the brief / tools/gen_coeffs.py). */
static const double bp_jy[] = {0.5, 1,  1.25, 1.5, 1.75, 2,  2.5, 3,  3.5, 4,  5,      6,
                               7,   8,  10,   12,  14,   16, 20,  24, 28,  32, 4194304};
static const double bp_i[] = {2,  2.5, 3,  3.5, 4,  5,  6,  7,  8,  10, 12,
                              14, 16,  20, 24,  28, 32, 40, 48, 56, 64, 709.78};
#define NELEM(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* Zeros of GSL's Y0 / Y1: scan for sign changes on a grid of step 0.05
 * (zeros are ~pi apart), then bisect on GSL's function down to adjacent
 * doubles.  Fills z[0..nz-1] with the first nz positive zeros. */
static void gsl_y_zeros(int (*g)(double, gsl_sf_result *), double *z, int nz)
{
    gsl_sf_result r;
    double x = 0.05, fx;
    int found = 0;
    g(x, &r);
    fx = r.val;
    while (found < nz) {
        double x2 = x + 0.05, f2;
        g(x2, &r);
        f2 = r.val;
        if ((fx < 0) != (f2 < 0)) {
            double a = x, b = x2, fa = fx;
            for (;;) {
                double m = 0.5 * (a + b);
                if (m <= a || m >= b) break;
                g(m, &r);
                if ((r.val < 0) == (fa < 0)) {
                    a = m;
                    fa = r.val;
                } else {
                    b = m;
                }
            }
            z[found++] = a;
        }
        x = x2;
        fx = f2;
    }
}

/* ------------------------------------------------------------------------ */
/* Special-function comparison                                               */
/* ------------------------------------------------------------------------ */

typedef gf_real (*gf_f1)(gf_real);
typedef int (*gsl_f1)(double, gsl_sf_result *);

enum { BOUND_JY, BOUND_ULP3 };

typedef struct {
    long tested;        /* points compared (GSL_SUCCESS)                   */
    long gsl_status;    /* points where GSL returned another status        */
    long failed;        /* points outside gsl.err + our_bound              */
    long gsl_err_big;   /* points where gsl.err > our_bound                 */
    long gsl_err_huge;  /* points where gsl.err > 10 our_bound              */
    long mp_judged;     /* GSL outside its estimate: judged against mpmath  */
    double worst;       /* max (|diff| - gsl.err) / our_bound              */
    double worst_x;
    double worst_raw;   /* max |diff| / our_bound                           */
} fstats;

#define MAX_PRINT 6

/* Points of the sets below where GSL is outside its OWN error estimate,
 * established with mpmath 1.2.1 at 50 digits (hi = nearest double to the
 * true value, lo = true - hi).  There the rule above cannot hold even for
 * an exact granflow, so granflow is judged against mpmath instead:
 * |granflow - (hi + lo)| <= our_bound.  Nothing else is exempted.
 *
 *   Y0(0x1.ebce88b9930efp-2 = 0.48028005249649558):
 *       GSL -0.47403429939337199 +- 4.34e-16, true -0.47403429939337145265;
 *       GSL is off by 5.41e-16 = 1.25 x its estimate; granflow
 *       -0.47403429939337138 is off by 6.9e-17 (1.25 ulp, 0.42 of our bound).
 * More generally GSL's Y0 error estimate on (0, 1) is exceeded at ~0.7% of
 * points, by up to 1.4x (3000-point scan of [0.05, 1] against mpmath), so a
 * point can fail the GSL rule while granflow is well inside its bound; a new
 * such point (after a change of the point sets) must be checked the same way
 * and added here, never absorbed by a wider bound. */
static const struct {
    const char *fn;
    double x, hi, lo;
} gsl_wrong[] = {
    {"Y0", 0x1.ebce88b9930efp-2, -0.47403429939337144, -1.381406843739257e-17},
};

/* index into gsl_wrong[] of (fn, x), or -1 */
static int gsl_wrong_find(const char *fn, double x)
{
    int i;
    for (i = 0; i < (int)(sizeof gsl_wrong / sizeof gsl_wrong[0]); i++)
        if (gsl_wrong[i].x == x && strcmp(gsl_wrong[i].fn, fn) == 0) return i;
    return -1;
}

static void compare_fn(const char *name, gf_f1 f, gsl_f1 g, int kind, const pointset *p,
                       double max_abs_x, fstats *st)
{
    long i;
    memset(st, 0, sizeof *st);
    st->worst = -D_INF;
    for (i = 0; i < p->n; i++) {
        double x = p->x[i], v, d, b, e;
        gsl_sf_result r;
        if (fabs(x) > max_abs_x) continue;
        if (g(x, &r) != GSL_SUCCESS) {
            st->gsl_status++;
            continue;
        }
        v = f(x);
        b = kind == BOUND_JY ? gf_test_jy_bound(x, r.val) : 3.0 * gf_test_ulp(r.val);
        d = fabs(v - r.val);
        st->tested++;
        if (r.err > b) st->gsl_err_big++;
        if (r.err > 10.0 * b) st->gsl_err_huge++;
        e = (d - r.err) / b;
        if (!(d <= r.err + b)) {
            int w = gsl_wrong_find(name, x);
            if (w >= 0) {
                double hi = gsl_wrong[w].hi, dm = fabs((v - hi) - gsl_wrong[w].lo);
                double bm = kind == BOUND_JY ? gf_test_jy_bound(x, hi) : 3.0 * gf_test_ulp(hi);
                printf("  %s at x = %.17g: GSL outside its estimate (mpmath); granflow is %.3g "
                       "from the true value = %.3g of our bound (%.3g ulp)%s\n",
                       name, x, dm, dm / bm, gf_test_ulp_err(v, hi, gsl_wrong[w].lo),
                       dm <= bm ? "" : "  -> FAIL");
                st->mp_judged++;
                if (dm <= bm) continue;
            }
            if (st->failed < MAX_PRINT)
                printf("  %s mismatch: x = %.17g (%a)  granflow = %.17g  gsl = %.17g +- %.3g"
                       "  bound = %.3g  excess = %.3g\n",
                       name, x, x, v, r.val, r.err, b, e);
            st->failed++;
            if (isnan(e)) e = D_INF;
        }
        if (e > st->worst) {
            st->worst = e;
            st->worst_x = x;
        }
        if (d / b > st->worst_raw) st->worst_raw = d / b;
    }
}

static void print_header(void)
{
    printf("%-10s %9s %7s %6s %12s %-24s %12s %10s %10s\n", "function", "tested", "gsl!ok",
           "fail", "worst_exc", "(at x)", "max|d|/bnd", "gsl.err>b", "err>10b");
}

static void print_stats(const char *name, const fstats *st)
{
    printf("%-10s %9ld %7ld %6ld %12.4g %-24.17g %12.4g %10ld %10ld\n", name, st->tested,
           st->gsl_status, st->failed, st->worst, st->worst_x, st->worst_raw, st->gsl_err_big,
           st->gsl_err_huge);
}

/* Beyond |x| = 700 (the header's I0/I1 claim stops there) up to the overflow
 * edge.  Three separate properties:
 *   (a) |x| past the true overflow threshold T: granflow gives +-inf;
 *   (b) GSL_SUCCESS, 700 < |x| <= T: the usual rule with 3 ulp;
 *   (c) GSL_EOVRFLW but |x| <= T: granflow must be finite; reference
 *       e^|x| I_scaled(x) computed as (s e^(|x|/2)) e^(|x|/2) with GSL's scaled
 *       function s (each exp <= 1 ulp in glibc, two products 1/2 ulp each:
 *       <= 3 ulp, we allow 4 ulp) plus GSL's relative error of s.
 * (b) and (c) extend the stated 3 ulp to the range the header leaves
 * unspecified (700 < |x| <= 713.98). */
typedef struct {
    long n_inf, bad_inf, n_ok, bad_ok, n_gap, bad_gap;
    double worst_ok, worst_gap;
} estats;

static void check_i_edge(const char *name, gf_f1 f, gsl_f1 g, gsl_f1 gs, double T_last,
                         int odd, const pointset *p, estats *st)
{
    long i;
    memset(st, 0, sizeof *st);
    st->worst_ok = st->worst_gap = -D_INF;
    for (i = 0; i < p->n; i++) {
        double x = p->x[i], ax = fabs(x), v;
        gsl_sf_result r;
        int s;
        if (ax <= 700.0) continue;
        v = f(x);
        if (ax > T_last) {
            double want = (odd && x < 0) ? -D_INF : D_INF;
            st->n_inf++;
            if (v != want) {
                if (st->bad_inf < MAX_PRINT)
                    printf("  %s overflow: x = %.17g (%a) granflow = %.17g, want %g\n", name, x,
                           x, v, want);
                st->bad_inf++;
            }
            continue;
        }
        s = g(x, &r);
        if (s == GSL_SUCCESS) {
            double b = 3.0 * gf_test_ulp(r.val), d = fabs(v - r.val), e = (d - r.err) / b;
            st->n_ok++;
            if (!(d <= r.err + b)) {
                if (st->bad_ok < MAX_PRINT)
                    printf("  %s (700,T] mismatch: x = %.17g (%a) granflow = %.17g gsl = %.17g "
                           "+- %.3g\n",
                           name, x, x, v, r.val, r.err);
                st->bad_ok++;
            }
            if (e > st->worst_ok) st->worst_ok = e;
        } else if (s == GSL_EOVRFLW) {
            gsl_sf_result rs;
            double h, ref, rerr, b, d, e;
            gs(x, &rs);
            h = exp(0.5 * ax);
            ref = (rs.val * h) * h;
            rerr = fabs(ref) * (rs.err / fabs(rs.val)) + 4.0 * gf_test_ulp(ref);
            b = 3.0 * gf_test_ulp(ref);
            d = fabs(v - ref);
            e = (d - rerr) / b;
            st->n_gap++;
            if (!isfinite(v) || !(d <= rerr + b)) {
                if (st->bad_gap < MAX_PRINT)
                    printf("  %s GSL-overflow gap: x = %.17g (%a) granflow = %.17g "
                           "ref = %.17g +- %.3g\n",
                           name, x, x, v, ref, rerr);
                st->bad_gap++;
            }
            if (e > st->worst_gap) st->worst_gap = e;
        } else {
            printf("  %s: unexpected GSL status %d at x = %.17g\n", name, s, x);
            st->bad_ok++;
        }
    }
}

/* gf_bessel_jy01 with all four outputs requested, one of them returned */
static gf_real jy01_pick(gf_real x, int k)
{
    gf_real v[4];
    int st = gf_bessel_jy01(x, &v[0], &v[1], &v[2], &v[3]);
    return st == GF_OK ? v[k] : D_NAN;
}
static gf_real jy01_j0(gf_real x) { return jy01_pick(x, 0); }
static gf_real jy01_y0(gf_real x) { return jy01_pick(x, 1); }
static gf_real jy01_j1(gf_real x) { return jy01_pick(x, 2); }
static gf_real jy01_y1(gf_real x) { return jy01_pick(x, 3); }

static void test_bessel(void)
{
    pointset pj = {0, 0, 0}, pi = {0, 0, 0}, ps = {0, 0, 0};
    fstats st;
    estats es;
    double z[50];
    int k, s;
    /* last doubles with finite I0, I1 (mpmath, see the top of the file) */
    const double T0 = 0x1.64fe5304e83e4p+9, T1 = 0x1.64fe69ff9fec7p+9;
    struct {
        const char *name;
        gf_f1 f;
        gsl_f1 g;
        int zeros;  /* 0: J0 (gsl zero), 1: J1, 2: Y0 (bisect), 3: Y1 */
        int neg;    /* also test negative x */
    } jy[4] = {
        {"J0", gf_bessel_j0, gsl_sf_bessel_J0_e, 0, 1},
        {"J1", gf_bessel_j1, gsl_sf_bessel_J1_e, 1, 1},
        {"Y0", gf_bessel_y0, gsl_sf_bessel_Y0_e, 2, 0},
        {"Y1", gf_bessel_y1, gsl_sf_bessel_Y1_e, 3, 0},
    };
    struct {
        const char *name;
        gf_f1 f;
        gsl_f1 g, gscaled;
        double lim, T;
        int scaled, odd;
    } ii[4] = {
        {"I0", gf_bessel_i0, gsl_sf_bessel_I0_e, gsl_sf_bessel_I0_scaled_e, 700, T0, 0, 0},
        {"I1", gf_bessel_i1, gsl_sf_bessel_I1_e, gsl_sf_bessel_I1_scaled_e, 700, T1, 0, 1},
        {"I0scaled", gf_bessel_i0_scaled, gsl_sf_bessel_I0_scaled_e, 0, 1e6, 0, 1, 0},
        {"I1scaled", gf_bessel_i1_scaled, gsl_sf_bessel_I1_scaled_e, 0, 1e6, 0, 1, 1},
    };

    printf("Bessel functions vs GSL: pass iff |gf - gsl.val| <= gsl.err + bound\n");
    printf("  worst_exc = max (|d| - gsl.err)/bound (<= 1 passes); max|d|/bnd ignores gsl.err;\n"
           "  gsl.err>b (err>10b) = points where GSL's own error estimate exceeds our bound\n"
           "  (ten times our bound); gsl!ok = points where GSL returned an error status.\n");
    print_header();

    for (k = 0; k < 4; k++) {
        pj.n = 0;
        rng_seed((uint64_t)(1 + k));
        ps_log(&pj, N_LOG, 1e-6, 1e4, 0);
        if (jy[k].neg) ps_log(&pj, N_NEG, 1e-6, 1e4, 1);
        if (jy[k].zeros >= 2) {
            gsl_y_zeros(jy[k].zeros == 2 ? gsl_sf_bessel_Y0_e : gsl_sf_bessel_Y1_e, z, 50);
        } else {
            for (s = 1; s <= 50; s++)
                z[s - 1] = jy[k].zeros == 0 ? gsl_sf_bessel_zero_J0((unsigned)s)
                                            : gsl_sf_bessel_zero_J1((unsigned)s);
        }
        for (s = 0; s < 50; s++) ps_around(&pj, z[s]);
        for (s = 0; s < NELEM(bp_jy); s++) ps_around(&pj, bp_jy[s]);
        compare_fn(jy[k].name, jy[k].f, jy[k].g, BOUND_JY, &pj, D_INF, &st);
        print_stats(jy[k].name, &st);
        GF_CHECK(st.failed == 0 && st.tested >= 1000000,
                 "%s vs GSL: %ld of %ld points outside gsl.err + bound (worst excess %.3g at "
                 "x = %.17g)",
                 jy[k].name, st.failed, st.tested, st.worst, st.worst_x);
    }

    /* gf_bessel_jy01: the same rule for each of its four outputs, on
     * log-uniform points, the first 50 zeros of each function and the
     * breakpoints (x >= 0 only: it rejects x < 0) */
    {
        struct {
            const char *name, *gname;
            gf_f1 f;
            gsl_f1 g;
        } jo[4] = {{"jy01:J0", "J0", jy01_j0, gsl_sf_bessel_J0_e},
                   {"jy01:Y0", "Y0", jy01_y0, gsl_sf_bessel_Y0_e},
                   {"jy01:J1", "J1", jy01_j1, gsl_sf_bessel_J1_e},
                   {"jy01:Y1", "Y1", jy01_y1, gsl_sf_bessel_Y1_e}};
        gf_real o[4];
        int st0, st1, st2;
        pj.n = 0;
        rng_seed(5);
        ps_log(&pj, N_LOG, 1e-6, 1e4, 0);
        gsl_y_zeros(gsl_sf_bessel_Y0_e, z, 50);
        for (s = 0; s < 50; s++) ps_around(&pj, z[s]);
        gsl_y_zeros(gsl_sf_bessel_Y1_e, z, 50);
        for (s = 0; s < 50; s++) ps_around(&pj, z[s]);
        for (s = 1; s <= 50; s++) {
            ps_around(&pj, gsl_sf_bessel_zero_J0((unsigned)s));
            ps_around(&pj, gsl_sf_bessel_zero_J1((unsigned)s));
        }
        for (s = 0; s < NELEM(bp_jy); s++) ps_around(&pj, bp_jy[s]);
        for (k = 0; k < 4; k++) {
            compare_fn(jo[k].gname, jo[k].f, jo[k].g, BOUND_JY, &pj, D_INF, &st);
            print_stats(jo[k].name, &st);
            GF_CHECK(st.failed == 0 && st.tested >= 1000000,
                     "%s vs GSL: %ld of %ld points outside gsl.err + bound (worst excess %.3g "
                     "at x = %.17g)",
                     jo[k].name, st.failed, st.tested, st.worst, st.worst_x);
        }
        /* statuses: NaN or x < 0 -> GF_EINVAL with NaN outputs; NULL outputs ok */
        o[0] = o[1] = o[2] = o[3] = 0.0;
        st0 = gf_bessel_jy01(-1.0, &o[0], &o[1], &o[2], &o[3]);
        st1 = gf_bessel_jy01(D_NAN, &o[0], &o[1], &o[2], &o[3]);
        st2 = gf_bessel_jy01(7.5, NULL, &o[1], NULL, NULL);
        GF_CHECK(st0 == GF_EINVAL && st1 == GF_EINVAL && isnan(o[0]) && isnan(o[2]) &&
                     isnan(o[3]) && st2 == GF_OK && o[1] == jy01_y0(7.5) &&
                     gf_bessel_jy01(7.5, NULL, NULL, NULL, NULL) == GF_OK,
                 "gf_bessel_jy01: statuses (x < 0: %d, NaN: %d, NULL outputs: %d)", st0, st1,
                 st2);
    }

    for (k = 0; k < 4; k++) {
        pointset *p = ii[k].scaled ? &ps : &pi;
        p->n = 0;
        rng_seed((uint64_t)(6 + k));
        ps_log(p, N_LOG, 1e-6, ii[k].lim, 0);
        ps_log(p, N_NEG, 1e-6, ii[k].lim, 1);
        for (s = 0; s < NELEM(bp_i); s++) {
            ps_around(p, bp_i[s]);
            ps_around(p, -bp_i[s]);
        }
        if (!ii[k].scaled) {
            /* the overflow edge: uniform on [700, 716], both signs, and the
             * neighbours of GSL's thresholds and of the true threshold */
            for (s = 0; s < 20000; s++) {
                double x = 700.0 + 16.0 * rng_u01();
                ps_push(p, (s & 1) ? -x : x);
            }
            ps_around(p, 708.78271289338397);
            ps_around(p, 709.78271289338397);
            ps_around(p, ii[k].T);
            ps_around(p, -ii[k].T);
            ps_around(p, 713.98);
        } else {
            ps_around(p, 713.98);
            ps_around(p, 1e6);
        }
        compare_fn(ii[k].name, ii[k].f, ii[k].g, BOUND_ULP3, p, ii[k].lim, &st);
        print_stats(ii[k].name, &st);
        GF_CHECK(st.failed == 0 && st.tested >= 1000000,
                 "%s vs GSL: %ld of %ld points outside gsl.err + 3 ulp (worst excess %.3g at "
                 "x = %.17g)",
                 ii[k].name, st.failed, st.tested, st.worst, st.worst_x);
        if (!ii[k].scaled) {
            check_i_edge(ii[k].name, ii[k].f, ii[k].g, ii[k].gscaled, ii[k].T, ii[k].odd, p, &es);
            printf("  %s beyond 700: %ld points past overflow (%ld not inf); %ld GSL-ok in "
                   "(700,T] (%ld bad, worst exc %.3g); %ld in GSL's overflow gap (%ld bad, "
                   "worst exc %.3g)\n",
                   ii[k].name, es.n_inf, es.bad_inf, es.n_ok, es.bad_ok, es.worst_ok, es.n_gap,
                   es.bad_gap, es.worst_gap);
            GF_CHECK(es.bad_inf == 0 && es.n_inf > 0,
                     "%s: %ld of %ld points with |x| > %.17g did not overflow to inf",
                     ii[k].name, es.bad_inf, es.n_inf, ii[k].T);
            GF_CHECK(es.bad_ok == 0 && es.bad_gap == 0 && es.n_gap > 0,
                     "%s on (700, %.17g] (beyond the stated 3 ulp range): %ld + %ld bad points",
                     ii[k].name, ii[k].T, es.bad_ok, es.bad_gap);
        }
    }
    free(pj.x);
    free(pi.x);
    free(ps.x);
}

/* ------------------------------------------------------------------------ */
/* Zeros                                                                     */
/* ------------------------------------------------------------------------ */

/* Besides the rule |gf - gsl| <= gsl.err + 1 ulp (GSL's err is loose, ~1e-11
 * at s = 1000), J(z - ulp) and J(z + ulp) must differ in sign: a zero within
 * 1 ulp lies between the neighbours.  The sign test uses GSL's J and counts
 * only where both |J| > err (sign certain). */
static void test_zeros(void)
{
    int which;
    for (which = 0; which < 2; which++) {
        const char *name = which ? "J1 zeros" : "J0 zeros";
        long bad = 0, big = 0, sign_tested = 0, sign_bad = 0;
        double worst = -D_INF;
        int s;
        for (s = 1; s <= 1000; s++) {
            gsl_sf_result r, ra, rb;
            double v = which ? gf_bessel_j1_zero(s) : gf_bessel_j0_zero(s);
            double u, d, e, za, zb;
            int st = which ? gsl_sf_bessel_zero_J1_e((unsigned)s, &r)
                           : gsl_sf_bessel_zero_J0_e((unsigned)s, &r);
            if (st != GSL_SUCCESS) {
                printf("  %s: GSL status %d at s = %d\n", name, st, s);
                bad++;
                continue;
            }
            u = gf_test_ulp(r.val);
            d = fabs(v - r.val);
            e = (d - r.err) / u;
            if (r.err > u) big++;
            if (e > worst) worst = e;
            if (!(d <= r.err + u)) {
                if (bad < MAX_PRINT)
                    printf("  %s mismatch s = %d: granflow = %.17g gsl = %.17g +- %.3g\n", name,
                           s, v, r.val, r.err);
                bad++;
            }
            za = nextafter(v, 0.0);
            zb = nextafter(v, D_INF);
            if (which) {
                gsl_sf_bessel_J1_e(za, &ra);
                gsl_sf_bessel_J1_e(zb, &rb);
            } else {
                gsl_sf_bessel_J0_e(za, &ra);
                gsl_sf_bessel_J0_e(zb, &rb);
            }
            if (fabs(ra.val) > ra.err && fabs(rb.val) > rb.err) {
                sign_tested++;
                if ((ra.val < 0) == (rb.val < 0)) {
                    if (sign_bad < MAX_PRINT)
                        printf("  %s s = %d: no sign change on [z-ulp, z+ulp], z = %.17g "
                               "(J = %.3g, %.3g)\n",
                               name, s, v, ra.val, rb.val);
                    sign_bad++;
                }
            }
        }
        printf("%-10s s=1..1000: %ld bad, worst (|d|-gsl.err)/ulp = %.3g, gsl.err > 1 ulp at %ld;"
               " sign change at z+-ulp: %ld certain, %ld bad\n",
               name, bad, worst, big, sign_tested, sign_bad);
        GF_CHECK(bad == 0, "%s: %ld of 1000 outside gsl.err + 1 ulp", name, bad);
        GF_CHECK(sign_bad == 0, "%s: %ld zeros without a sign change within 1 ulp", name,
                 sign_bad);
    }
    GF_CHECK(isnan(gf_bessel_j0_zero(0)) && isnan(gf_bessel_j0_zero(-3)) &&
                 isnan(gf_bessel_j1_zero(0)) && isnan(gf_bessel_j1_zero(-3)),
             "zeros: s < 1 must give NaN");
}

/* ------------------------------------------------------------------------ */
/* Root finding vs gsl_root_fsolver_brent                                    */
/* ------------------------------------------------------------------------ */

typedef struct {
    int kind;
    double p;    /* parameter (J0 problems: unused) */
    long evals;  /* function evaluations             */
} rctx;

enum { R_COSX, R_CUBIC, R_J0, R_EXP, R_ATAN, R_SQRT2, R_KEPLER, R_NKIND };

static const char *rname[R_NKIND] = {"cos(x)-x",        "x^3-2x-5",    "J0(x)",
                                     "exp(x)-2",        "atan(1e3(x-.3))", "x^2-2",
                                     "x-0.9sin(x)-1"};

static double rf_eval(double x, rctx *c, double *df)
{
    gsl_sf_result r;
    double f = 0, d = 0;
    c->evals++;
    switch (c->kind) {
    case R_COSX: f = cos(x) - x; d = -sin(x) - 1.0; break;
    case R_CUBIC: f = (x * x - 2.0) * x - 5.0; d = 3.0 * x * x - 2.0; break;
    case R_J0:
        gsl_sf_bessel_J0_e(x, &r);
        f = r.val;
        gsl_sf_bessel_J1_e(x, &r);
        d = -r.val;
        break;
    case R_EXP: f = exp(x) - 2.0; d = exp(x); break;
    case R_ATAN: {
        double t = 1000.0 * (x - 0.3);
        f = atan(t);
        d = 1000.0 / (1.0 + t * t);
        break;
    }
    case R_SQRT2: f = x * x - 2.0; d = 2.0 * x; break;
    case R_KEPLER: f = x - 0.9 * sin(x) - 1.0; d = 1.0 - 0.9 * cos(x); break;
    default: break;
    }
    if (df) *df = d;
    return f;
}

static gf_real rf_gf(gf_real x, void *ctx) { return rf_eval(x, (rctx *)ctx, NULL); }
static void rf_gf_fdf(gf_real x, void *ctx, gf_real *f, gf_real *df)
{
    *f = rf_eval(x, (rctx *)ctx, df);
}
static double rf_gsl(double x, void *ctx) { return rf_eval(x, (rctx *)ctx, NULL); }

static void test_roots(void)
{
    struct {
        int kind;
        double a, b, root, root_err; /* true root and its uncertainty */
    } pb[12];
    const double tols[3][2] = {{1e-6, 0}, {1e-10, 0}, {0, 1e-14}};
    int np = 0, i, t;
    long bad_gf = 0, bad_gsl = 0, bad_agree = 0, bad_iter = 0, bad_newton = 0, bad_br = 0;
    long sum_gf = 0, sum_gsl = 0, sum_nt = 0;
    const unsigned js[4] = {1, 2, 5, 20};
    gsl_root_fsolver *sv = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);

#define PB(k, aa, bb, rr, ee)                                                                 \
    do {                                                                                      \
        pb[np].kind = (k); pb[np].a = (aa); pb[np].b = (bb); pb[np].root = (rr);              \
        pb[np].root_err = (ee); np++;                                                         \
    } while (0)
    /* reference roots: mpmath, 30 digits, rounded; err = 1 ulp */
    PB(R_COSX, 0.0, 1.0, 0.739085133215160641655312087674, 1.2e-16);
    PB(R_CUBIC, 2.0, 3.0, 2.09455148154232659148238654057, 4.5e-16);
    for (i = 0; i < 4; i++) {
        gsl_sf_result r;
        gsl_sf_bessel_zero_J0_e(js[i], &r);
        PB(R_J0, r.val - 1.0, r.val + 1.0, r.val, r.err);
    }
    PB(R_EXP, 0.0, 2.0, 0.693147180559945309417232121458, 1.2e-16);
    PB(R_ATAN, -1.0, 2.0, 0.3, 0.0); /* f(x) = 0 exactly at the double 0.3 */
    PB(R_SQRT2, 0.0, 2.0, 1.41421356237309504880168872421, 2.3e-16);
    PB(R_KEPLER, 0.0, 3.0, 1.86208668687453225493331956745, 2.3e-16);
#undef PB

    printf("\nRoot finders: evaluations after the two end points (gf Brent / GSL Brent /"
           " gf Newton from a + 0.3 (b - a))\n");
    printf("%-16s %-8s %-8s %6s %6s %6s  %-22s %-22s\n", "f", "abs_tol", "rel_tol", "gfB",
           "gslB", "gfN", "gf Brent root", "GSL Brent root");
    for (t = 0; t < 3; t++) {
        double at = tols[t][0], rt = tols[t][1];
        for (i = 0; i < np; i++) {
            rctx c = {pb[i].kind, 0, 0};
            gf_root_result res, resn;
            gsl_function F;
            double tol, lo, hi, groot, fcheck, x0;
            int st, stn, it = 0, gst;
            long gsl_evals;

            /* granflow Brent */
            st = gf_root_brent(rf_gf, &c, pb[i].a, pb[i].b, at, rt, 200, &res);
            if (st == GF_OK && res.iterations != (int)(c.evals - 2)) {
                if (bad_iter < MAX_PRINT)
                    printf("  %s: iterations = %d but %ld evaluations were made\n",
                           rname[pb[i].kind], res.iterations, c.evals);
                bad_iter++;
            }
            /* tolerance on the root: the final bracket is at most abs + rel |r|
             * (+ 4 eps |r|) wide and contains the root; we allow twice that
             * (GSL's stopping rule below is 2 abs + 2 rel min|x|), plus the
             * uncertainty of the reference root and 2 ulp of rounding noise
             * of f near the root */
            tol = 2.0 * (at + rt * fabs(pb[i].root)) + pb[i].root_err +
                  2.0 * gf_test_ulp(pb[i].root);
            fcheck = rf_eval(res.root, &c, NULL);
            if (st != GF_OK || !(fabs(res.root - pb[i].root) <= tol) ||
                !(res.lo <= res.root && res.root <= res.hi) || res.f_root != fcheck) {
                if (bad_gf < MAX_PRINT)
                    printf("  gf_root_brent %s tol (%g, %g): status %d root %.17g (true %.17g) "
                           "bracket [%.17g, %.17g] f_root %.3g (f there %.3g)\n",
                           rname[pb[i].kind], at, rt, st, res.root, pb[i].root, res.lo, res.hi,
                           res.f_root, fcheck);
                bad_gf++;
            }
            /* documented stop: [lo, hi] no wider than abs_tol + rel_tol |root|
             * + 4 eps |root| + 2 DBL_TRUE_MIN, or f(root) == 0 */
            if (st == GF_OK && res.f_root != 0.0 &&
                !(res.hi - res.lo <=
                  at + rt * fabs(res.root) + 4.0 * DBL_EPSILON * fabs(res.root) + 0x1p-1073)) {
                if (bad_br < MAX_PRINT)
                    printf("  gf_root_brent %s tol (%g, %g): final bracket [%.17g, %.17g] "
                           "wider than abs + rel |root| + 4 eps |root|\n",
                           rname[pb[i].kind], at, rt, res.lo, res.hi);
                bad_br++;
            }

            /* GSL Brent with the same stopping rule: width < 2 abs + 2 rel min|x| */
            c.evals = 0;
            F.function = rf_gsl;
            F.params = &c;
            gsl_root_fsolver_set(sv, &F, pb[i].a, pb[i].b);
            do {
                it++;
                gst = gsl_root_fsolver_iterate(sv);
                if (gst != GSL_SUCCESS) break;
                lo = gsl_root_fsolver_x_lower(sv);
                hi = gsl_root_fsolver_x_upper(sv);
                gst = gsl_root_test_interval(lo, hi, 2.0 * at, 2.0 * rt);
            } while (gst == GSL_CONTINUE && it < 200);
            groot = gsl_root_fsolver_root(sv);
            gsl_evals = c.evals - 2;
            if (gst != GSL_SUCCESS || !(fabs(groot - pb[i].root) <= tol)) {
                if (bad_gsl < MAX_PRINT)
                    printf("  GSL brent %s tol (%g, %g): status %d root %.17g (true %.17g)\n",
                           rname[pb[i].kind], at, rt, gst, groot, pb[i].root);
                bad_gsl++;
            }
            if (!(fabs(groot - res.root) <= 2.0 * tol)) {
                printf("  gf and GSL Brent disagree on %s tol (%g, %g): %.17g vs %.17g\n",
                       rname[pb[i].kind], at, rt, res.root, groot);
                bad_agree++;
            }

            /* granflow Newton from 30% into the bracket (the mid-point is
             * the root itself for the J0 brackets) */
            c.evals = 0;
            x0 = pb[i].a + 0.3 * (pb[i].b - pb[i].a);
            stn = gf_root_newton(rf_gf_fdf, &c, x0, pb[i].a, pb[i].b, at, rt, 200, &resn);
            if (stn != GF_OK || !(fabs(resn.root - pb[i].root) <= tol) ||
                !(resn.lo <= resn.root && resn.root <= resn.hi)) {
                if (bad_newton < MAX_PRINT)
                    printf("  gf_root_newton %s tol (%g, %g): status %d root %.17g (true %.17g)"
                           " bracket [%.17g, %.17g]\n",
                           rname[pb[i].kind], at, rt, stn, resn.root, pb[i].root, resn.lo,
                           resn.hi);
                bad_newton++;
            }
            printf("%-16s %-8.2g %-8.2g %6d %6ld %6d  %-22.17g %-22.17g\n", rname[pb[i].kind],
                   at, rt, res.iterations, gsl_evals, resn.iterations, res.root, groot);
            sum_gf += res.iterations;
            sum_gsl += gsl_evals;
            sum_nt += resn.iterations;
        }
    }
    printf("%-16s %-17s %6ld %6ld %6ld\n", "total", "", sum_gf, sum_gsl, sum_nt);
    gsl_root_fsolver_free(sv);
    GF_CHECK(bad_gf == 0, "gf_root_brent: %ld problems not solved within tolerance", bad_gf);
    GF_CHECK(bad_br == 0, "gf_root_brent: %ld final brackets wider than the tolerance", bad_br);
    GF_CHECK(bad_iter == 0, "gf_root_brent: %ld iteration counts != evaluations - 2", bad_iter);
    GF_CHECK(bad_gsl == 0, "GSL brent: %ld problems not solved within tolerance", bad_gsl);
    GF_CHECK(bad_agree == 0, "gf and GSL Brent disagree beyond both tolerances on %ld problems",
             bad_agree);
    GF_CHECK(bad_newton == 0, "gf_root_newton: %ld problems not solved within tolerance",
             bad_newton);
}

/* ------------------------------------------------------------------------ */
/* Quadrature vs gsl_integration_qag                                         */
/* ------------------------------------------------------------------------ */
/*
 * Tolerance = qag's abserr + T + R, with
 *
 *  T (truncation): the header's bound for f analytic inside the Bernstein
 *    ellipse E_rho of each panel, 64 M rho^-2n / (15 (rho^2 - 1)) times the
 *    panel length, summed over the panels: (b - a) 64 M rho^-2n / (15 (rho^2-1))
 *    with M = max |f| over all the panels' ellipses.  The ellipse of a panel
 *    with centre c and half-length h is c + h (w + 1/w)/2, |w| = rho: it
 *    reaches |Re(z - c)| <= h (rho + 1/rho)/2 =: A and |Im z| <= h (rho -
 *    1/rho)/2 =: B.  Analytic bounds of M (max modulus on the closed ellipse):
 *      exp(z):        exp(c_max + A)
 *      1/(1 + z^2):   poles at +-i; |z -+ i| >= 1 - B, so M <= 1/(1 - B)^2 (B < 1)
 *      z^(3/2):       branch cut on (-inf, 0]; need c_min - A > 0; M <= (c_max + A)^1.5
 *      z J0(z):       |J0(z)| <= e^|Im z| (integral representation), M <= (c_max + A) e^B
 *      cos(10 z):     |cos(10 z)| <= cosh(10 B)
 *    T is minimised over rho on a grid (any rho with f analytic gives a bound).
 *    n = 16 with 4 panels makes T < 1e-30 for all five integrands; n = 8 with
 *    8 panels and n = 32 on one panel are also run, with their own T printed.
 *
 *  R (rounding): each of the N = n * panels terms w_i h f(x_i) carries the
 *    error of f (<= 4 u Fmax for these libm/GSL-based integrands), of the
 *    weight and the products (3 u), and of the node x_i = c + h t_i (|dx| <=
 *    3 u X with X = max(|a|, |b|), giving |f'| 3 u X); recursive summation of
 *    N terms adds (N - 1) u sum |terms| <= (N - 1) u (b - a) Fmax.  Doubled
 *    for second-order terms:
 *        R = 2 u (b - a) [(N + 7) Fmax + 3 X F'max]
 *    with Fmax >= max |f|, F'max >= max |f'| on [a, b] listed per integrand.
 *
 * The result is also compared with the exact integral (tolerance T + R +
 * the error of the exact value), which is the stronger test since qag's
 * abserr is floored at 50 eps |integral|.
 */

enum { Q_EXP, Q_RUNGE, Q_X32, Q_XJ0, Q_COS10, Q_NKIND };

static const char *qname[Q_NKIND] = {"exp(x) [0,1]", "1/(1+x^2) [0,1]", "x^1.5 [1,2]",
                                     "x J0(x) [0,5]", "cos(10x) [0,1]"};

static double qf(double x, int kind)
{
    gsl_sf_result r;
    switch (kind) {
    case Q_EXP: return exp(x);
    case Q_RUNGE: return 1.0 / (1.0 + x * x);
    case Q_X32: return x * sqrt(x);
    case Q_XJ0: gsl_sf_bessel_J0_e(x, &r); return x * r.val;
    case Q_COS10: return cos(10.0 * x);
    default: return D_NAN;
    }
}

static gf_real qf_gf(gf_real x, void *ctx) { return qf(x, *(int *)ctx); }
static double qf_gsl(double x, void *ctx) { return qf(x, *(int *)ctx); }

/* M(rho) for the integrand on panels of half-length h with centres in
 * [cmin, cmax]; returns D_INF where f is not analytic in the ellipse. */
static double q_ellipse_max(int kind, double rho, double h, double cmin, double cmax)
{
    double A = h * (rho + 1.0 / rho) / 2.0, B = h * (rho - 1.0 / rho) / 2.0;
    switch (kind) {
    case Q_EXP: return exp(cmax + A);
    case Q_RUNGE: return B < 1.0 ? 1.0 / ((1.0 - B) * (1.0 - B)) : D_INF;
    case Q_X32: return cmin - A > 0.0 ? pow(cmax + A, 1.5) : D_INF;
    case Q_XJ0: return (cmax + A) * exp(B);
    case Q_COS10: return cosh(10.0 * B);
    default: return D_INF;
    }
}

static double q_trunc_bound(int kind, double a, double b, int n, int panels)
{
    double h = (b - a) / (2.0 * panels), best = D_INF, rho;
    double cmin = a + h, cmax = b - h;
    for (rho = 1.01; rho < 1e3; rho *= 1.01) {
        double M = q_ellipse_max(kind, rho, h, cmin, cmax);
        double T = (b - a) * 64.0 * M / (15.0 * (rho * rho - 1.0) * pow(rho, 2.0 * n));
        if (T < best) best = T;
    }
    return best;
}

static void test_quad(void)
{
    struct {
        double a, b, fmax, dfmax, exact, exact_err;
    } q[Q_NKIND];
    const int cfg[3][2] = {{16, 4}, {8, 8}, {32, 1}};
    gsl_integration_workspace *ws = gsl_integration_workspace_alloc(1000);
    gsl_sf_result j1;
    long bad_qag = 0, bad_exact = 0;
    int k, c;

    gsl_sf_bessel_J1_e(5.0, &j1);
    /* a, b, Fmax, F'max (upper bounds on [a, b]), exact value, its error */
    q[Q_EXP].a = 0; q[Q_EXP].b = 1; q[Q_EXP].fmax = M_E; q[Q_EXP].dfmax = M_E;
    q[Q_EXP].exact = M_E - 1.0; q[Q_EXP].exact_err = 2.0 * gf_test_ulp(M_E);
    q[Q_RUNGE].a = 0; q[Q_RUNGE].b = 1; q[Q_RUNGE].fmax = 1; q[Q_RUNGE].dfmax = 0.65;
    q[Q_RUNGE].exact = M_PI_4; q[Q_RUNGE].exact_err = gf_test_ulp(M_PI_4);
    q[Q_X32].a = 1; q[Q_X32].b = 2; q[Q_X32].fmax = 2.83; q[Q_X32].dfmax = 2.13;
    q[Q_X32].exact = 0.4 * (4.0 * M_SQRT2 - 1.0); q[Q_X32].exact_err = 4.0 * gf_test_ulp(1.86);
    /* |x J0(x)| <= sqrt(2 x / pi) <= 1.8 on [0, 5]; |(x J0)'| = |J0 - x J1| <= 1 + 5 * 0.59 */
    q[Q_XJ0].a = 0; q[Q_XJ0].b = 5; q[Q_XJ0].fmax = 1.8; q[Q_XJ0].dfmax = 4.0;
    q[Q_XJ0].exact = 5.0 * j1.val; q[Q_XJ0].exact_err = 5.0 * j1.err + gf_test_ulp(1.64);
    q[Q_COS10].a = 0; q[Q_COS10].b = 1; q[Q_COS10].fmax = 1; q[Q_COS10].dfmax = 10;
    q[Q_COS10].exact = sin(10.0) / 10.0; q[Q_COS10].exact_err = 2.0 * gf_test_ulp(0.0544);

    printf("\nQuadrature: gf_quad_gauss_legendre vs gsl_integration_qag (GAUSS61, epsrel 1e-13)"
           "\n");
    printf("%-16s %3s %3s %-22s %10s %10s %10s %10s %10s\n", "integrand", "n", "pan",
           "granflow", "gf-qag", "qag.err", "T", "R", "gf-exact");
    for (k = 0; k < Q_NKIND; k++) {
        double res, aerr, a = q[k].a, b = q[k].b;
        int kind = k, gst;
        gsl_function F;
        F.function = qf_gsl;
        F.params = &kind;
        gst = gsl_integration_qag(&F, a, b, 0.0, 1e-13, 1000, GSL_INTEG_GAUSS61, ws, &res, &aerr);
        /* GSL_EROUND: qag's abserr is floored at 50 eps int|f|, which for
         * cos(10x) (int|f| ~ 0.64, result ~ 0.054) is above 1e-13 |result|;
         * qag then still returns its best result and a valid abserr, which
         * is all the tolerance uses. */
        if (gst == GSL_EROUND) {
            printf("  (qag: GSL_EROUND on %s, abserr %.3g used)\n", qname[k], aerr);
        } else if (gst != GSL_SUCCESS) {
            printf("  qag status %d on %s\n", gst, qname[k]);
            bad_qag++;
        }
        for (c = 0; c < 3; c++) {
            int n = cfg[c][0], panels = cfg[c][1], st;
            double g = D_NAN, T = q_trunc_bound(k, a, b, n, panels);
            double X = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
            double R = 2.0 * U53 * (b - a) *
                       ((n * panels + 7) * q[k].fmax + 3.0 * X * q[k].dfmax);
            st = gf_quad_gauss_legendre(qf_gf, &kind, a, b, n, panels, &g);
            printf("%-16s %3d %3d %-22.17g %10.2e %10.2e %10.2e %10.2e %10.2e\n", qname[k], n,
                   panels, g, g - res, aerr, T, R, g - q[k].exact);
            if (st != GF_OK || !(fabs(g - res) <= aerr + T + R)) {
                printf("  FAIL vs qag: %s n=%d panels=%d status %d |gf - qag| = %.3g > %.3g\n",
                       qname[k], n, panels, st, fabs(g - res), aerr + T + R);
                bad_qag++;
            }
            if (st != GF_OK || !(fabs(g - q[k].exact) <= q[k].exact_err + T + R)) {
                printf("  FAIL vs exact: %s n=%d panels=%d |gf - exact| = %.3g > %.3g\n",
                       qname[k], n, panels, fabs(g - q[k].exact), q[k].exact_err + T + R);
                bad_exact++;
            }
        }
    }
    gsl_integration_workspace_free(ws);
    GF_CHECK(bad_qag == 0, "quadrature: %ld cases differ from qag beyond abserr + T + R",
             bad_qag);
    GF_CHECK(bad_exact == 0, "quadrature: %ld cases differ from the exact integral beyond T + R",
             bad_exact);
}

int main(void)
{
    gsl_set_error_handler_off();
    test_bessel();
    test_zeros();
    test_roots();
    test_quad();
    return gf_test_finish("test_gsl");
}
