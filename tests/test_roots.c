/* Edge cases of the root finders (gf_root_brent, gf_root_newton) and of
 * gf_quad_gauss_legendre, against the contracts documented in granflow.h.
 * No GSL needed. */
#define GRANFLOW_IMPLEMENTATION
#include "granflow.h"

#include <float.h>
#include <stdio.h>

#include "gf_test.h"

#define U53 (DBL_EPSILON / 2.0) /* unit roundoff (no hex literal: the matrix builds this as C++11) */
/* INFINITY and NAN are float; as double they do not trip -Wdouble-promotion */
#define D_INF ((double)INFINITY)
#define D_NAN ((double)NAN)

/* ------------------------------------------------------------------------ */
/* Test functions                                                            */
/* ------------------------------------------------------------------------ */

enum {
    F_LIN,       /* x - p                                   */
    F_NOSIGN,    /* x^2 + 1                                 */
    F_ZERO,      /* 0                                       */
    F_CONST,     /* 1                                       */
    F_NAN_AT,    /* NaN at x == p, else x - 0.3             */
    F_NAN_MID,   /* NaN on (0.2, 0.8), else x - 0.3         */
    F_ATAN,      /* atan(1000 (x - 0.3))                    */
    F_SIN,       /* sin x                                   */
    F_CUBE,      /* x^3                                     */
    F_SQRT2,     /* x^2 - 2                                 */
    F_COSX,      /* cos x - x                               */
    F_ATAN20,    /* atan(20 (x - 0.3))                      */
    F_LIN_WRONG, /* x - 0.3 with derivative -1 (wrong sign) */
    F_LIN_DF0    /* x - 0.3 with derivative 0 everywhere    */
};

typedef struct {
    int kind;
    double p;
    long evals;
} fctx;

static double fval(double x, fctx *c, double *df)
{
    double f = 0, d = 0;
    c->evals++;
    switch (c->kind) {
    case F_LIN: f = x - c->p; d = 1; break;
    case F_NOSIGN: f = x * x + 1.0; d = 2.0 * x; break;
    case F_ZERO: f = 0; d = 0; break;
    case F_CONST: f = 1; d = 0; break;
    case F_NAN_AT: f = x == c->p ? D_NAN : x - 0.3; d = 1; break;
    case F_NAN_MID: f = (x > 0.2 && x < 0.8) ? D_NAN : x - 0.3; d = f == f ? 1.0 : D_NAN; break;
    case F_ATAN: {
        double t = 1000.0 * (x - 0.3);
        f = atan(t);
        d = 1000.0 / (1.0 + t * t);
        break;
    }
    case F_SIN: f = sin(x); d = cos(x); break;
    case F_CUBE: f = x * x * x; d = 3.0 * x * x; break;
    case F_SQRT2: f = x * x - 2.0; d = 2.0 * x; break;
    case F_COSX: f = cos(x) - x; d = -sin(x) - 1.0; break;
    case F_ATAN20: {
        double t = 20.0 * (x - 0.3);
        f = atan(t);
        d = 20.0 / (1.0 + t * t);
        break;
    }
    case F_LIN_WRONG: f = x - 0.3; d = -1.0; break;
    case F_LIN_DF0: f = x - 0.3; d = 0.0; break;
    default: break;
    }
    if (df) *df = d;
    return f;
}

static gf_real f_gf(gf_real x, void *ctx) { return fval(x, (fctx *)ctx, NULL); }
static void fdf_gf(gf_real x, void *ctx, gf_real *f, gf_real *df)
{
    *f = fval(x, (fctx *)ctx, df);
}

/* Solve with Brent (newton == 0) or Newton from x0. */
static int solve(int newton, int kind, double p, double x0, double a, double b, double at,
                 double rt, int max_iter, gf_root_result *out, long *evals)
{
    fctx c;
    int st;
    c.kind = kind;
    c.p = p;
    c.evals = 0;
    if (newton)
        st = gf_root_newton(fdf_gf, &c, x0, a, b, at, rt, max_iter, out);
    else
        st = gf_root_brent(f_gf, &c, a, b, at, rt, max_iter, out);
    if (evals) *evals = c.evals;
    return st;
}

static double f_at(int kind, double p, double x)
{
    fctx c;
    c.kind = kind;
    c.p = p;
    c.evals = 0;
    return fval(x, &c, NULL);
}

static const char *mname(int newton) { return newton ? "newton" : "brent"; }

static void print_res(const char *what, int newton, int st, const gf_root_result *r, long ev)
{
    printf("  %s %s: status %d (%s) root %.17g f_root %.3g [%.17g, %.17g] iterations %d"
           " (evaluations %ld)\n",
           mname(newton), what, st, gf_strerror(st), r->root, r->f_root, r->lo, r->hi,
           r->iterations, ev);
}

/* An out struct poisoned so that a solver that forgets a field is seen. */
static void poison(gf_root_result *r)
{
    r->root = r->f_root = r->lo = r->hi = 12345.0;
    r->iterations = -7;
}

/* Sign change (or zero) of the test function on [lo, hi]. */
static int brackets(int kind, double p, double lo, double hi)
{
    double fl = f_at(kind, p, lo), fh = f_at(kind, p, hi);
    return (fl <= 0 && fh >= 0) || (fl >= 0 && fh <= 0);
}

/* GF_OK result consistent with the contract: lo <= root <= hi inside the
 * original bracket, f_root == f(root), iterations within [0, max_iter]. */
static int ok_result(int st, const gf_root_result *r, int kind, double p, double a, double b,
                     int max_iter)
{
    double lo = a < b ? a : b, hi = a < b ? b : a;
    return st == GF_OK && r->lo <= r->root && r->root <= r->hi && lo <= r->lo && r->hi <= hi &&
           r->f_root == f_at(kind, p, r->root) && r->iterations >= 0 &&
           r->iterations <= max_iter;
}

/* ------------------------------------------------------------------------ */
/* Root-finder edge cases, for both methods                                  */
/* ------------------------------------------------------------------------ */

static void test_root_edges(int nw)
{
    gf_root_result r;
    long ev;
    int st, ok, i;
    const char *m = mname(nw);

    /* no sign change */
    poison(&r);
    st = solve(nw, F_NOSIGN, 0, 0.5, -1.0, 2.0, 1e-12, 0, 100, &r, &ev);
    ok = st == GF_EINVAL && isnan(r.root);
    poison(&r);
    st = solve(nw, F_LIN, 5.0, 0.5, 0.0, 1.0, 1e-12, 0, 100, &r, &ev);
    ok = ok && st == GF_EINVAL && isnan(r.root);
    if (!ok) print_res("no sign change", nw, st, &r, ev);
    GF_CHECK(ok, "%s: no sign change must give GF_EINVAL with root NaN", m);

    /* root exactly at an end point (f(a) = 0, f(b) = 0, also reversed) */
    {
        const double ab[4][2] = {{0.25, 1.0}, {0.0, 0.25}, {1.0, 0.25}, {0.25, 0.0}};
        ok = 1;
        for (i = 0; i < 4; i++) {
            poison(&r);
            st = solve(nw, F_LIN, 0.25, 0.5 * (ab[i][0] + ab[i][1]), ab[i][0], ab[i][1], 1e-12,
                       0, 100, &r, &ev);
            if (!(st == GF_OK && r.root == 0.25 && r.f_root == 0.0 &&
                  r.lo <= r.root && r.root <= r.hi)) {
                print_res("root at end point", nw, st, &r, ev);
                ok = 0;
            }
        }
        GF_CHECK(ok, "%s: a root at an end point must give GF_OK with that end point", m);
    }

    /* f == 0 everywhere: GF_OK at once (no evaluation beyond the ends) */
    poison(&r);
    st = solve(nw, F_ZERO, 0, 0.5, 0.0, 1.0, 1e-12, 0, 100, &r, &ev);
    ok = st == GF_OK && r.f_root == 0.0 && r.root >= 0.0 && r.root <= 1.0 && r.iterations == 0;
    if (!ok) print_res("f == 0", nw, st, &r, ev);
    GF_CHECK(ok, "%s: f == 0 everywhere must give GF_OK immediately", m);

    /* f constant nonzero */
    poison(&r);
    st = solve(nw, F_CONST, 0, 0.5, 0.0, 1.0, 1e-12, 0, 100, &r, &ev);
    ok = st == GF_EINVAL && isnan(r.root);
    if (!ok) print_res("f == 1", nw, st, &r, ev);
    GF_CHECK(ok, "%s: constant nonzero f must give GF_EINVAL", m);

    /* NaN at an end point */
    ok = 1;
    for (i = 0; i < 2; i++) {
        double nan_at = i ? 1.0 : 0.0;
        poison(&r);
        st = solve(nw, F_NAN_AT, nan_at, 0.5, 0.0, 1.0, 1e-12, 0, 100, &r, &ev);
        if (!(st == GF_EINVAL && isnan(r.root))) {
            print_res("NaN at an end point", nw, st, &r, ev);
            ok = 0;
        }
    }
    GF_CHECK(ok, "%s: f NaN at an end point must give GF_EINVAL", m);

    /* NaN only in the interior.  The root 0.3 lies inside the NaN region
     * (0.2, 0.8), so no bracket narrower than 0.6 can be formed without an
     * evaluation in it: with max_iter = 100 the solver must meet the NaN. */
    {
        const double x0s[3] = {0.5, 0.1, 0.9};
        ok = 1;
        for (i = 0; i < (nw ? 3 : 1); i++) {
            poison(&r);
            st = solve(nw, F_NAN_MID, 0, x0s[i], 0.0, 1.0, 1e-12, 0, 100, &r, &ev);
            if (!(st == GF_EINVAL && isnan(r.root))) {
                print_res("NaN in the interior", nw, st, &r, ev);
                ok = 0;
            }
        }
        GF_CHECK(ok, "%s: f NaN in the interior must give GF_EINVAL", m);
    }

    /* iteration bound: atan(1000 (x - 0.3)) on [-10, 7] to 1e-15 */
    ok = 1;
    for (i = 1; i <= 2; i++) {
        poison(&r);
        st = solve(nw, F_ATAN, 0, 6.0, -10.0, 7.0, 1e-15, 0, i, &r, &ev);
        if (!(st == GF_ENOCONV && r.lo <= r.root && r.root <= r.hi && r.lo >= -10.0 &&
              r.hi <= 7.0 && r.lo < r.hi && brackets(F_ATAN, 0, r.lo, r.hi) &&
              r.f_root == f_at(F_ATAN, 0, r.root) && r.iterations <= i)) {
            print_res("max_iter 1/2", nw, st, &r, ev);
            ok = 0;
        }
    }
    GF_CHECK(ok, "%s: max_iter 1 and 2 on a hard problem must give GF_ENOCONV with a valid "
                 "bracket", m);

    /* bad arguments */
    {
        struct {
            const char *what;
            double x0, a, b, at, rt;
            int max_iter;
        } bad[] = {
            {"a NaN", 0.5, D_NAN, 1, 1e-12, 0, 100},
            {"b NaN", 0.5, 0, D_NAN, 1e-12, 0, 100},
            {"a -inf", 0.5, -D_INF, 1, 1e-12, 0, 100},
            {"b +inf", 0.5, 0, D_INF, 1e-12, 0, 100},
            {"abs_tol < 0", 0.5, 0, 1, -1e-12, 0, 100},
            {"rel_tol < 0", 0.5, 0, 1, 1e-12, -1e-12, 100},
            {"both tol < 0", 0.5, 0, 1, -1e-12, -1e-12, 100},
            {"abs_tol NaN", 0.5, 0, 1, D_NAN, 0, 100},
            {"rel_tol NaN", 0.5, 0, 1, 1e-12, D_NAN, 100},
            {"abs_tol inf", 0.5, 0, 1, D_INF, 0, 100},
            {"max_iter 0", 0.5, 0, 1, 1e-12, 0, 0},
            {"max_iter -1", 0.5, 0, 1, 1e-12, 0, -1},
            {"x0 NaN", D_NAN, 0, 1, 1e-12, 0, 100},
        };
        int nbad = (int)(sizeof bad / sizeof bad[0]) - (nw ? 0 : 1);
        ok = 1;
        for (i = 0; i < nbad; i++) {
            poison(&r);
            st = solve(nw, F_LIN, 0.3, bad[i].x0, bad[i].a, bad[i].b, bad[i].at, bad[i].rt,
                       bad[i].max_iter, &r, &ev);
            if (!(st == GF_EINVAL && isnan(r.root))) {
                print_res(bad[i].what, nw, st, &r, ev);
                ok = 0;
            }
        }
        {
            fctx c;
            c.kind = F_LIN;
            c.p = 0.3;
            c.evals = 0;
            st = nw ? gf_root_newton(fdf_gf, &c, 0.5, 0, 1, 1e-12, 0, 100, NULL)
                    : gf_root_brent(f_gf, &c, 0, 1, 1e-12, 0, 100, NULL);
            if (st != GF_EINVAL) {
                printf("  %s out == NULL: status %d\n", m, st);
                ok = 0;
            }
        }
        GF_CHECK(ok, "%s: bad arguments (NaN/inf ends or tolerances, negative tolerances, "
                     "max_iter < 1, out NULL) must give GF_EINVAL with root NaN", m);
    }

    /* reversed bracket a > b */
    {
        struct {
            int kind;
            double p, x0, a, b, root;
        } rv[2] = {{F_LIN, 0.3, 0.5, 1.0, 0.0, 0.3},
                   {F_COSX, 0, 0.5, 1.0, 0.0, 0.739085133215160641655312087674}};
        ok = 1;
        for (i = 0; i < 2; i++) {
            poison(&r);
            st = solve(nw, rv[i].kind, rv[i].p, rv[i].x0, rv[i].a, rv[i].b, 1e-12, 0, 100, &r,
                       &ev);
            if (!(ok_result(st, &r, rv[i].kind, rv[i].p, rv[i].a, rv[i].b, 100) &&
                  fabs(r.root - rv[i].root) <= 2e-12 + 2.0 * gf_test_ulp(rv[i].root))) {
                print_res("reversed bracket", nw, st, &r, ev);
                ok = 0;
            }
        }
        GF_CHECK(ok, "%s: reversed bracket (a > b) must work", m);
    }

    /* several roots in the bracket: sin on [0.5, 10] (pi, 2pi, 3pi), from
     * x0 = 5 and x0 = 9.9 for Newton */
    ok = 1;
    for (i = 0; i < 2; i++) {
        int k;
        double best = D_INF;
        poison(&r);
        st = solve(nw, F_SIN, 0, i ? 9.9 : 5.0, 0.5, 10.0, 1e-12, 0, 100, &r, &ev);
        for (k = 1; k <= 3; k++) {
            double d = fabs(r.root - k * 3.14159265358979323846);
            if (d < best) best = d;
        }
        if (!(ok_result(st, &r, F_SIN, 0, 0.5, 10.0, 100) && best <= 2e-12 + 4.0 * U53 * 10.0)) {
            print_res("several roots", nw, st, &r, ev);
            ok = 0;
        }
    }
    GF_CHECK(ok, "%s: several roots in the bracket: must return one of them", m);

    /* Triple root: x^3 on [-1, 2], abs_tol 1e-10.
     * Brent: the header bounds the evaluations by ~ (log2((b - a)/tol))^2;
     *   its final bracket is < 2 tol wide and contains 0, so |root| <= 2 tol.
     * Newton: a Newton step on x^3 is x -> 2x/3, so the search stops at
     *   |step| = |x|/3 <= tol with |root| <= 2 tol; a bisection stop leaves
     *   |root| <= |step| <= tol.  Budget: ~55 pure Newton steps
     *   (log(1.5/3e-10)/log 1.5) plus ~35 bisections (log2(3/1e-10)), so
     *   max_iter = 100 must be enough.  */
    {
        double tol = 1e-10, kb = ceil(log2(3.0 / tol));
        int max_iter = nw ? 100 : (int)(kb * kb);
        poison(&r);
        st = solve(nw, F_CUBE, 0, 1.5, -1.0, 2.0, tol, 0, max_iter, &r, &ev);
        printf("  %s x^3 on [-1, 2], abs_tol 1e-10: status %d, root %.3g, %d iterations "
               "(limit %d)\n",
               m, st, r.root, r.iterations, max_iter);
        GF_CHECK(ok_result(st, &r, F_CUBE, 0, -1.0, 2.0, max_iter) &&
                     fabs(r.root) <= 2.0 * tol,
                 "%s: x^3 (triple root) must converge within %d evaluations (status %d, "
                 "root %.3g, %d iterations)",
                 m, max_iter, st, r.root, r.iterations);
    }

    /* abs_tol = rel_tol = 0.  Brent's documented stop: the bracket [lo, hi]
     * is no wider than abs_tol + rel_tol |root| + 4 eps |root| + 2
     * DBL_TRUE_MIN, or f(root) == 0 -- with zero tolerances only the floor
     * 4 eps |root| is left, so it must end at full precision, not loop.
     * Two checks:
     * (1) both methods terminate (GF_OK, iterations <= max_iter) with the
     *     root within 2 ulp of the true root;
     * (2) Brent: the final bracket obeys the documented floor (or f(root)
     *     == 0).
     * sqrt(2) is not a double and fl(x^2 - 2) != 0 near it; atan(1000 (x -
     * 0.3)) is exactly 0 at the double 0.3. */
    {
        struct {
            int kind;
            double a, b, x0, root;
        } zt[3] = {{F_SQRT2, 1.0, 2.0, 1.5, 1.41421356237309504880168872421},
                   {F_COSX, 0.0, 1.0, 0.5, 0.739085133215160641655312087674},
                   {F_ATAN, -10.0, 7.0, 0.5, 0.3}};
        int ok2 = 1;
        ok = 1;
        for (i = 0; i < 3; i++) {
            poison(&r);
            st = solve(nw, zt[i].kind, 0, zt[i].x0, zt[i].a, zt[i].b, 0.0, 0.0, 200, &r, &ev);
            printf("  %s %s tol 0: status %d, root %.17g, [%.17g, %.17g] (%.0f ulp), f_root %.3g,"
                   " %d iterations\n",
                   m, zt[i].kind == F_SQRT2 ? "x^2-2" : zt[i].kind == F_COSX ? "cos(x)-x" : "atan",
                   st, r.root, r.lo, r.hi, (r.hi - r.lo) / gf_test_ulp(r.root), r.f_root,
                   r.iterations);
            if (!(ok_result(st, &r, zt[i].kind, 0, zt[i].a, zt[i].b, 200) &&
                  fabs(r.root - zt[i].root) <= 2.0 * gf_test_ulp(zt[i].root))) {
                print_res("tolerance 0", nw, st, &r, ev);
                ok = 0;
            }
            if (!nw && st == GF_OK &&
                !(r.f_root == 0.0 ||
                  r.hi - r.lo <= 4.0 * DBL_EPSILON * fabs(r.root) + 2.0 * 4.9406564584124654e-324))
                ok2 = 0;
        }
        GF_CHECK(ok, "%s: abs_tol = rel_tol = 0 must terminate within max_iter at full precision",
                 m);
        if (!nw)
            GF_CHECK(ok2, "brent: abs_tol = rel_tol = 0: final bracket wider than the "
                          "documented floor 4 eps |root| with f(root) != 0");
    }
}

/* Plain (unsafeguarded) Newton from x0: the number of evaluations
 * gf_root_newton would make on the same path (x0, each iterate, and the
 * point after the last step, which is <= tol).  Returns -1 unless every
 * step stays strictly inside [a, b] and is at most half the one before
 * (and the first at most half of |b - a|): then no safeguard of the
 * header's method ("a Newton step is taken when it stays inside the
 * current bracket and shrinks |f| fast enough") has cause to reject a
 * step, and the safeguarded method must follow the same path. */
static int plain_newton(int kind, double x0, double a, double b, double at, double rt)
{
    fctx c;
    double x = x0, prev = fabs(b - a), lo = a < b ? a : b, hi = a < b ? b : a;
    int k;
    c.kind = kind;
    c.p = 0;
    c.evals = 0;
    for (k = 1; k <= 100; k++) {
        double d, f = fval(x, &c, &d), step = f / d;
        if (f == 0.0) return k;
        if (fabs(step) <= at + rt * fabs(x)) return k + 1;
        if (!(fabs(step) <= 0.5 * prev)) return -1;
        prev = fabs(step);
        x -= step;
        if (!(x > lo && x < hi)) return -1;
    }
    return -1;
}

static void test_newton_specific(void)
{
    gf_root_result r;
    long ev;
    int st, ok, i;
    struct {
        const char *what;
        int kind;
        double x0, a, b, root;
    } nc[] = {
        {"f'(x0) = 0 (x^2 - 2 from 0)", F_SQRT2, 0.0, 0.0, 2.0, 1.41421356237309504880168872421},
        {"f'(x0) = 0 (sin from pi/2)", F_SIN, 1.5707963267948966, 0.5, 4.0,
         3.14159265358979323846},
        {"step leaves the bracket (atan 20(x-.3) from 4)", F_ATAN20, 4.0, -1.0, 5.0, 0.3},
        {"step leaves the bracket (atan 1e3(x-.3) from -9)", F_ATAN, -9.0, -10.0, 7.0, 0.3},
        {"wrong-sign derivative from 0.5", F_LIN_WRONG, 0.5, 0.0, 1.0, 0.3},
        {"wrong-sign derivative from 0.8", F_LIN_WRONG, 0.8, 0.0, 1.0, 0.3},
        {"wrong-sign derivative from 0.1", F_LIN_WRONG, 0.1, 0.0, 1.0, 0.3},
        {"derivative 0 everywhere", F_LIN_DF0, 0.7, 0.0, 1.0, 0.3},
    };
    int n = (int)(sizeof nc / sizeof nc[0]);
    for (i = 0; i < n; i++) {
        /* tolerance 1e-12: a bisection stop leaves |root - r| <= |step| <= tol,
         * a Newton stop on a simple root is quadratically closer; 2 tol + 2 ulp */
        poison(&r);
        st = solve(1, nc[i].kind, 0, nc[i].x0, nc[i].a, nc[i].b, 1e-12, 0, 200, &r, &ev);
        ok = ok_result(st, &r, nc[i].kind, 0, nc[i].a, nc[i].b, 200) &&
             fabs(r.root - nc[i].root) <= 2e-12 + 2.0 * gf_test_ulp(nc[i].root);
        printf("  newton %-48s status %d root %.17g, %d iterations\n", nc[i].what, st, r.root,
               r.iterations);
        GF_CHECK(ok, "newton: %s must converge via bisection (status %d, root %.17g)", nc[i].what,
                 st, r.root);
    }
    /* Where plain Newton converges inside the bracket with shrinking steps,
     * the safeguarded method must not need more evaluations than it (one
     * spare for the final evaluation convention). */
    {
        struct {
            const char *what;
            int kind;
            double x0, a, b, at, rt, root;
        } pn[] = {
            {"sin from 3 on [0.5, 4]", F_SIN, 3.0, 0.5, 4.0, 1e-12, 0, 3.14159265358979323846},
            {"sin from 3 on [0.5, 4], rel 1e-15", F_SIN, 3.0, 0.5, 4.0, 0, 1e-15,
             3.14159265358979323846},
            {"cos(x)-x from 0.5 on [0, 1]", F_COSX, 0.5, 0.0, 1.0, 1e-12, 0,
             0.739085133215160641655312087674},
            {"x^2-2 from 1.5 on [1, 2]", F_SQRT2, 1.5, 1.0, 2.0, 1e-12, 0,
             1.41421356237309504880168872421},
            {"x^2-2 from 1.5 on [1, 2], rel 1e-15", F_SQRT2, 1.5, 1.0, 2.0, 0, 1e-15,
             1.41421356237309504880168872421},
            {"atan(20(x-.3)) from 0.32 on [-1, 5]", F_ATAN20, 0.32, -1.0, 5.0, 1e-12, 0, 0.3},
        };
        int npn = (int)(sizeof pn / sizeof pn[0]);
        ok = 1;
        for (i = 0; i < npn; i++) {
            int K = plain_newton(pn[i].kind, pn[i].x0, pn[i].a, pn[i].b, pn[i].at, pn[i].rt);
            poison(&r);
            st = solve(1, pn[i].kind, 0, pn[i].x0, pn[i].a, pn[i].b, pn[i].at, pn[i].rt, 200, &r,
                       &ev);
            printf("  newton %-40s plain Newton %d evaluations, gf_root_newton %d (root %.17g)\n",
                   pn[i].what, K, r.iterations, r.root);
            if (K < 0 || !ok_result(st, &r, pn[i].kind, 0, pn[i].a, pn[i].b, 200) ||
                r.iterations > K + 1 ||
                !(fabs(r.root - pn[i].root) <=
                  2.0 * (pn[i].at + pn[i].rt * fabs(pn[i].root)) + 2.0 * gf_test_ulp(pn[i].root)))
                ok = 0;
        }
        GF_CHECK(ok, "newton: on problems where plain Newton converges inside the bracket, "
                     "gf_root_newton must take no more evaluations than it (+1)");
    }

    /* x0 outside [a, b]: not specified by the header ("from x0 in it"); at
     * least no root outside the bracket may come back */
    poison(&r);
    st = solve(1, F_LIN, 0.3, 5.0, 0.0, 1.0, 1e-12, 0, 100, &r, &ev);
    printf("  newton x0 outside the bracket: status %d (%s), root %.17g\n", st, gf_strerror(st),
           r.root);
    GF_CHECK(st == GF_EINVAL || (st == GF_OK && r.root >= 0.0 && r.root <= 1.0),
             "newton: x0 outside [a, b] returned status %d root %.17g", st, r.root);
}

/* ------------------------------------------------------------------------ */
/* Quadrature                                                                */
/* ------------------------------------------------------------------------ */

/* p(x) = sum_{k=0}^{d} c_k x^k, c_k = (k+1)/s^(k+1), s the interval length,
 * integrated over [0, s]: each term gives exactly 1, I = d + 1.  The c_k are
 * exact doubles for s = 1, 2. */
typedef struct {
    int deg, kind;  /* kind 0: p above, 1: P_n(x)^2, 2: NaN for x > .5, 3: inf at x > .9 */
    double s;
    long evals;
} qctx;

static double legendre(int n, double x)
{
    double p0 = 1.0, p1 = x;
    int k;
    if (n == 0) return 1.0;
    for (k = 1; k < n; k++) {
        double p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);
        p0 = p1;
        p1 = p2;
    }
    return p1;
}

static gf_real qf(gf_real x, void *vc)
{
    qctx *c = (qctx *)vc;
    c->evals++;
    switch (c->kind) {
    case 0: {
        double v = 0.0;
        int k;
        for (k = c->deg; k >= 0; k--) v = v * x + (k + 1) / pow(c->s, k + 1);
        return v;
    }
    case 1: {
        double v = legendre(c->deg, x);
        return v * v;
    }
    case 2: return x > 0.5 ? D_NAN : 1.0;
    case 3: return x > 0.9 ? D_INF : 1.0;
    default: return 1.0;
    }
}

static void test_quad(void)
{
    const int ns[4] = {4, 8, 16, 32};
    qctx c;
    double res;
    int i, st, ok;

    /* Exactness for degree 2n - 1.  Bound on the rounding error, all terms
     * w_i h p(x_i) > 0 (x >= 0, c_k >= 0), first order in u = 2^-53:
     *   Horner on p with c_k >= 0, x >= 0: relative <= gamma_2d ~ 2 d u
     *   weight, h, product:               relative <= 3 u
     *   recursive sum of N = n panels terms: <= (N - 1) u sum|terms|
     *   node x_i = c + h t_i:  |dx| <= 6 u X (t_i, h t_i, the sum, c, h each
     *     rounded; X = max(|a|, |b|)); its effect sum w_i h |p'(x_i)| |dx| <=
     *     6 u X (p(b) - p(a)), because the rule is exact for p' (degree 2n-2)
     *     and p' >= 0.
     * sum|terms| = I up to the same error, so, doubling for second-order terms,
     *   |Q - I| <= 2 u [(2 d + N + 3) I + 6 X (p(b) - p(a))].
     * (For n = 32 this is ~8e-14 relative: x^63 is conditioned ~63.) */
    ok = 1;
    for (i = 0; i < 4; i++) {
        int n = ns[i], d = 2 * n - 1, pc;
        for (pc = 0; pc < 4; pc++) {
            const int panels_list[4] = {1, 3, 1, 3};
            int panels = panels_list[pc];
            double s = pc < 2 ? 1.0 : 2.0, I = d + 1, pb = 0, bound, e;
            int k;
            for (k = 0; k <= d; k++) pb += (k + 1) / s; /* p(s); p(0) = 1/s */
            bound = 2.0 * U53 * ((2 * d + n * panels + 3) * I + 6.0 * s * (pb - 1.0 / s));
            c.deg = d;
            c.kind = 0;
            c.s = s;
            c.evals = 0;
            res = D_NAN;
            st = gf_quad_gauss_legendre(qf, &c, 0.0, s, n, panels, &res);
            e = fabs(res - I);
            printf("  quad n=%2d panels=%d [0,%g] degree %2d: error %.3g (%.3g of the bound), "
                   "%ld evaluations\n",
                   n, panels, s, d, res - I, e / bound, c.evals);
            if (!(st == GF_OK && e <= bound)) ok = 0;
            /* reversed interval: the sign flips */
            res = D_NAN;
            st = gf_quad_gauss_legendre(qf, &c, s, 0.0, n, panels, &res);
            if (!(st == GF_OK && fabs(res + I) <= bound)) {
                printf("  quad reversed [%g,0] n=%d panels=%d: status %d result %.17g\n", s, n,
                       panels, st, res);
                ok = 0;
            }
        }
    }
    GF_CHECK(ok, "quad: degree 2n-1 polynomials must be integrated exactly up to rounding "
                 "(and a > b flips the sign)");

    /* Degree 2n is not exact, and the nodes are the zeros of P_n: the rule
     * gives ~0 for P_n(x)^2 while the integral is 2/(2n+1).  At a computed
     * node |P_n| <= |P_n'| |dx| + recurrence error <= (n(n+1)/2 * 6 u) + n^2 u
     * <= 5 n^2 u, so Q <= (sum w) (5 n^2 u)^2 = 50 n^4 u^2; doubled. */
    ok = 1;
    for (i = 0; i < 4; i++) {
        int n = ns[i];
        double bound = 100.0 * pow(n, 4.0) * U53 * U53;
        c.deg = n;
        c.kind = 1;
        c.s = 1;
        res = D_NAN;
        st = gf_quad_gauss_legendre(qf, &c, -1.0, 1.0, n, 1, &res);
        printf("  quad n=%2d on P_n^2: %.3g (bound %.3g, integral %.3g)\n", n, res, bound,
               2.0 / (2 * n + 1));
        if (!(st == GF_OK && fabs(res) <= bound)) ok = 0;
    }
    GF_CHECK(ok, "quad: the nodes must be the zeros of P_n (rule on P_n^2 gives ~0)");

    /* bad n, bad panels, bad end points, NULL result */
    {
        const int badn[] = {0, 1, 2, 3, 5, 7, 12, 31, 33, 64, -4};
        int nb = (int)(sizeof badn / sizeof badn[0]);
        c.kind = 0;
        c.deg = 3;
        c.s = 1;
        ok = 1;
        for (i = 0; i < nb; i++) {
            st = gf_quad_gauss_legendre(qf, &c, 0.0, 1.0, badn[i], 1, &res);
            if (st != GF_EINVAL) {
                printf("  quad n=%d: status %d\n", badn[i], st);
                ok = 0;
            }
        }
        GF_CHECK(ok, "quad: n not in {4, 8, 16, 32} must give GF_EINVAL");
        ok = gf_quad_gauss_legendre(qf, &c, 0.0, 1.0, 8, 0, &res) == GF_EINVAL &&
             gf_quad_gauss_legendre(qf, &c, 0.0, 1.0, 8, -3, &res) == GF_EINVAL;
        GF_CHECK(ok, "quad: panels < 1 must give GF_EINVAL");
        ok = gf_quad_gauss_legendre(qf, &c, D_NAN, 1.0, 8, 1, &res) == GF_EINVAL &&
             gf_quad_gauss_legendre(qf, &c, 0.0, D_NAN, 8, 1, &res) == GF_EINVAL &&
             gf_quad_gauss_legendre(qf, &c, -D_INF, 1.0, 8, 1, &res) == GF_EINVAL &&
             gf_quad_gauss_legendre(qf, &c, 0.0, D_INF, 8, 1, &res) == GF_EINVAL &&
             gf_quad_gauss_legendre(qf, &c, 0.0, 1.0, 8, 1, NULL) == GF_EINVAL;
        GF_CHECK(ok, "quad: NaN/inf end points or result == NULL must give GF_EINVAL");
    }

    /* f returning NaN (x > 0.5) or inf (x > 0.9): GF_EINVAL with NaN result */
    ok = 1;
    for (i = 2; i <= 3; i++) {
        int n;
        for (n = 4; n <= 32; n *= 2) {
            c.kind = i;
            res = 0.0;
            st = gf_quad_gauss_legendre(qf, &c, 0.0, 1.0, n, 2, &res);
            if (!(st == GF_EINVAL && isnan(res))) {
                printf("  quad f %s n=%d: status %d result %.17g\n", i == 2 ? "NaN" : "inf", n,
                       st, res);
                ok = 0;
            }
        }
    }
    GF_CHECK(ok, "quad: f returning NaN/inf must give GF_EINVAL with a NaN result");

    /* a == b gives exactly 0 */
    c.kind = 0;
    c.deg = 5;
    c.s = 1;
    res = D_NAN;
    st = gf_quad_gauss_legendre(qf, &c, 0.7, 0.7, 16, 3, &res);
    GF_CHECK(st == GF_OK && res == 0.0, "quad: a == b must give 0 (status %d, result %.17g)", st,
             res);
}

int main(void)
{
    printf("Root finders: brent\n");
    test_root_edges(0);
    printf("Root finders: newton\n");
    test_root_edges(1);
    test_newton_specific();
    printf("Quadrature\n");
    test_quad();
    return gf_test_finish("test_roots");
}
