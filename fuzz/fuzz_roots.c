/* libFuzzer harness: gf_root_brent, gf_root_newton, gf_quad_gauss_legendre.
 *
 * Input: a function description, then one Brent, one Newton and one
 * quadrature call with fuzzed brackets, tolerances, max_iter, order and
 * panel count (see read_fn / read_end / read_tol / read_iter / the body).
 * The functions: polynomials of degree <= 5 with fuzzed coefficients, the
 * same with NaN or +-inf beyond a fuzzed point, steps (discontinuous),
 * signed powers |x - t|^k (flat and steep roots), poles 1/(x - t), sin,
 * exp overflow, and a function that turns NaN after a fuzzed number of
 * calls.  Newton's derivative is exact, NaN, inf, 0, a constant or of the
 * wrong sign.
 *
 * max_iter is capped at 10000 for speed, except that INT_MAX is also tried
 * (the tolerance floor of both root finders is documented to end every
 * search; a search that does not end is a timeout, i.e. a finding).  Panel
 * counts are 1..64 or outside [1, GF_QUAD_MAX_PANELS] (rejected by the
 * header), never a valid huge count (seconds per call).
 *
 * Checks (header comments of the three functions):
 *   - the status is in enum gf_status; bad arguments (NaN/inf end or
 *     tolerance, negative tolerance, max_iter < 1) and f returning NaN give
 *     GF_EINVAL, which leaves root NaN;
 *   - GF_OK: root, lo, hi finite, lo <= hi, all inside [a, b];
 *     0 <= iterations <= max_iter; f_root == f(root) (not NaN); f changes
 *     sign on [lo, hi]; Brent: hi - lo <= abs_tol + rel_tol |root| +
 *     4 eps |root| + 2 DBL_TRUE_MIN, or f(root) == 0;
 *   - GF_ENOCONV: iterations == max_iter, and the best bracket [lo, hi]
 *     finite inside [a, b];
 *   - never more than max_iter calls after the two end points, and
 *     iterations == calls - 2 (the header's definition);
 *   - f is only ever called inside [a, b];
 *   - quadrature: GF_EINVAL for n outside {4, 8, 16, 32}, panels outside
 *     [1, GF_QUAD_MAX_PANELS], NaN/inf ends, f returning NaN/inf; GF_OK
 *     exactly otherwise unless the sum overflows; GF_OK with a finite
 *     result, else NaN; polynomials of degree <= 2n - 1 integrated exactly
 *     (to rounding), also over [b, a] (the sign flips); f only called
 *     inside [a, b]. */
#define GRANFLOW_IMPLEMENTATION
#include "../granflow.h"
#include "../tests/contract.h"
#include "fuzz_common.h"

enum {
    K_POLY,      /* sum c[i] x^i */
    K_POLY_NAN,  /* poly, NaN for x > t */
    K_POLY_INF,  /* poly, +-inf (sign of x) for x > t */
    K_STEP,      /* x < t ? c0 : c1 */
    K_POW,       /* sign(x - t) |x - t|^k, k in (0, 8] */
    K_POLE,      /* 1 / (x - t) */
    K_SIN,       /* sin(c0 x + c1) */
    K_EXP,       /* exp(c0 x) - c1 (overflows to inf) */
    K_NAN_AFTER, /* poly, NaN from call number n_nan on (not a function of x) */
    K_COUNT
};

typedef struct {
    int kind, deg, dmode;
    double c[6], t, k, dconst;
    long n_nan;
    /* bookkeeping */
    long calls;
    int saw_nan, saw_nonfinite, outside, far_outside;
    double lo, hi; /* the bracket f may be called in */
    double slack;  /* how far outside counts as rounding (quadrature) */
} fn_ctx;

static double poly(const fn_ctx *c, double x)
{
    double s = 0;
    int i;
    for (i = c->deg; i >= 0; i--) s = s * x + c->c[i];
    return s;
}

static double dpoly(const fn_ctx *c, double x)
{
    double s = 0;
    int i;
    for (i = c->deg; i >= 1; i--) s = s * x + i * c->c[i];
    return s;
}

/* the function, without bookkeeping */
static double fn_eval(const fn_ctx *c, double x, long call)
{
    switch (c->kind) {
    case K_POLY: return poly(c, x);
    case K_POLY_NAN: return x > c->t ? NAN : poly(c, x);
    case K_POLY_INF: return x > c->t ? (x > 0 ? HUGE_VAL : -HUGE_VAL) : poly(c, x);
    case K_STEP: return x < c->t ? c->c[0] : c->c[1];
    case K_POW: {
        double d = x - c->t, p = pow(fabs(d), c->k);
        return d < 0 ? -p : p;
    }
    case K_POLE: return 1.0 / (x - c->t);
    case K_SIN: return sin(c->c[0] * x + c->c[1]);
    case K_EXP: return exp(c->c[0] * x) - c->c[1];
    default: return call >= c->n_nan ? NAN : poly(c, x);
    }
}

static double fn_deriv(const fn_ctx *c, double x)
{
    double d;
    switch (c->kind) {
    case K_POLY: case K_POLY_NAN: case K_POLY_INF: case K_NAN_AFTER: d = dpoly(c, x); break;
    case K_STEP: d = 0; break;
    case K_POW: d = c->k * pow(fabs(x - c->t), c->k - 1); break;
    case K_POLE: d = -1.0 / ((x - c->t) * (x - c->t)); break;
    case K_SIN: d = c->c[0] * cos(c->c[0] * x + c->c[1]); break;
    default: d = c->c[0] * exp(c->c[0] * x); break;
    }
    switch (c->dmode) {
    case 0: return d;
    case 1: return NAN;
    case 2: return HUGE_VAL;
    case 3: return 0;
    case 4: return c->dconst;
    default: return -d;
    }
}

static double ulp(double x)
{
    double ax = fabs(x);
    return fz_finite(ax) ? nextafter(ax, HUGE_VAL) - ax : 0;
}

static void note_call(fn_ctx *c, double x, double y)
{
    c->calls++;
    if (y != y) c->saw_nan = 1;
    if (!fz_finite(y)) c->saw_nonfinite = 1;
    if (!(x >= c->lo && x <= c->hi)) c->outside = 1;
    /* more than rounding outside: quadrature nodes of panels a few ulps
       wide round past an end (among subnormals the panel width h rounds by
       DBL_TRUE_MIN / 2, and panels of them add up) */
    if (!(x >= c->lo - c->slack && x <= c->hi + c->slack)) c->far_outside = 1;
}

static double fn(double x, void *ctx)
{
    fn_ctx *c = (fn_ctx *)ctx;
    double y = fn_eval(c, x, c->calls);
    note_call(c, x, y);
    return y;
}

static void fdf(double x, void *ctx, double *f, double *df)
{
    fn_ctx *c = (fn_ctx *)ctx;
    *f = fn_eval(c, x, c->calls);
    *df = fn_deriv(c, x);
    note_call(c, x, *f);
}

static void reset(fn_ctx *c, double a, double b)
{
    c->calls = 0;
    c->saw_nan = c->saw_nonfinite = c->outside = c->far_outside = 0;
    c->lo = a < b ? a : b;
    c->hi = a < b ? b : a;
    c->slack = 4 * fmax(ulp(c->lo), ulp(c->hi));
}

/* a coefficient: raw, small integer, or special */
static double read_coef(fz_in *in)
{
    uint8_t m = fz_u8(in);
    switch (m & 3) {
    case 0: return fz_raw(in);
    case 1: return (double)((int)(m >> 2) - 32);          /* -32..31 */
    case 2: return ((double)fz_int(in)) / 65536.0;         /* moderate */
    default: return fz_special((uint8_t)(m >> 2));
    }
}

static void read_fn(fz_in *in, fn_ctx *c)
{
    uint8_t k = fz_u8(in);
    int i;
    memset(c, 0, sizeof *c);
    c->kind = k % K_COUNT;
    c->deg = (k >> 4) % 6;
    c->dmode = fz_u8(in) % 6;
    for (i = 0; i <= c->deg; i++) c->c[i] = read_coef(in);
    if (c->kind == K_STEP || c->kind == K_SIN || c->kind == K_EXP) {
        c->c[0] = read_coef(in);
        c->c[1] = read_coef(in);
    }
    c->t = read_coef(in);
    c->k = 8.0 * fz_frac(in);
    if (!(c->k > 1e-3)) c->k = 1e-3;
    c->dconst = read_coef(in);
    c->n_nan = fz_u8(in);
}

static double read_end(fz_in *in)
{
    uint8_t m = fz_u8(in);
    switch (m & 3) {
    case 0: return fz_raw(in);
    case 1: return (double)((int)(m >> 2) - 32) / 8.0;     /* -4..3.875 */
    case 2: return ((double)fz_int(in)) / 1024.0;
    default: return fz_special((uint8_t)(m >> 2));
    }
}

static double read_tol(fz_in *in)
{
    uint8_t m = fz_u8(in);
    switch (m & 3) {
    case 0: return 0.0;
    case 1: return pow(10.0, -(double)(m >> 2) / 2.0);     /* 1 .. 1e-31.5 */
    case 2: return fz_raw(in);
    default: return fz_special((uint8_t)(m >> 2));
    }
}

/* max_iter: small, capped at 10000, or INT_MAX / INT_MIN / 0 */
static int read_iter(fz_in *in)
{
    uint8_t m = fz_u8(in);
    int v = fz_int(in);
    switch (m & 7) {
    case 0: case 1: return (int)(int8_t)(v & 0xff);
    case 2: case 3: return v % 10001;
    case 4: return 10000;
    case 5: return INT_MAX;
    case 6: return m & 8 ? INT_MIN : 0;
    default: return 1 + (v & 63);
    }
}

static int args_bad(double a, double b, double at, double rt, int max_iter)
{
    return !(fz_finite(a) && fz_finite(b) && fz_finite(at) && fz_finite(rt) && at >= 0 && rt >= 0 && max_iter >= 1);
}

static int pure(const fn_ctx *c) { return c->kind != K_NAN_AFTER; }

static int sign_change(double fl, double fh)
{
    return (fl <= 0 && fh >= 0) || (fl >= 0 && fh <= 0);
}

static void check_root(const char *who, int brent, fn_ctx *c, double a, double b, double at, double rt,
                       int max_iter, int st, const gf_root_result *r)
{
    double lo = a < b ? a : b, hi = a < b ? b : a;
    fz_check(gfc_status(st));
    FZ_REQUIRE(c->calls <= (long)max_iter + 2 || max_iter < 1, brent ? "brent: more than max_iter calls after the end points"
                                                                    : "newton: more than max_iter calls after the end points");
    if (args_bad(a, b, at, rt, max_iter)) FZ_REQUIRE(st == GF_EINVAL, brent ? "brent: bad arguments not GF_EINVAL" : "newton: bad arguments not GF_EINVAL");
    if (c->saw_nan) FZ_REQUIRE(st == GF_EINVAL, brent ? "brent: f returned NaN but not GF_EINVAL" : "newton: f returned NaN but not GF_EINVAL");
    FZ_REQUIRE(!c->outside, brent ? "brent: f called outside [a, b]" : "newton: f called outside [a, b]");
    if (st == GF_EINVAL) {
        FZ_REQUIRE(fz_isnan(r->root), brent ? "brent: GF_EINVAL with a root" : "newton: GF_EINVAL with a root");
        return;
    }
    FZ_REQUIRE(r->iterations == c->calls - 2, brent ? "brent: iterations != calls after the two end points"
                                                    : "newton: iterations != calls after the two end points");
    FZ_REQUIRE(fz_finite(r->lo) && fz_finite(r->hi) && r->lo <= r->hi && r->lo >= lo && r->hi <= hi,
               brent ? "brent: final bracket not finite inside [a, b]" : "newton: final bracket not finite inside [a, b]");
    if (st == GF_ENOCONV) {
        FZ_REQUIRE(r->iterations == max_iter, brent ? "brent: GF_ENOCONV before max_iter calls" : "newton: GF_ENOCONV before max_iter calls");
    } else if (st == GF_OK) {
        FZ_REQUIRE(fz_finite(r->root) && r->root >= lo && r->root <= hi,
                   brent ? "brent: GF_OK with a root not finite inside [a, b]" : "newton: GF_OK with a root not finite inside [a, b]");
        FZ_REQUIRE(r->iterations >= 0 && r->iterations <= max_iter, brent ? "brent: iterations outside [0, max_iter]" : "newton: iterations outside [0, max_iter]");
        FZ_REQUIRE(!fz_isnan(r->f_root), brent ? "brent: GF_OK with f(root) NaN" : "newton: GF_OK with f(root) NaN");
        if (pure(c)) {
            FZ_REQUIRE(fz_same(r->f_root, fn_eval(c, r->root, 0)), brent ? "brent: f_root != f(root)" : "newton: f_root != f(root)");
            FZ_REQUIRE(sign_change(fn_eval(c, r->lo, 0), fn_eval(c, r->hi, 0)),
                       brent ? "brent: f does not change sign on [lo, hi]" : "newton: f does not change sign on [lo, hi]");
        }
        if (brent && r->f_root != 0) {
            double ar = fabs(r->root);
            double tol = at + rt * ar + 4 * DBL_EPSILON * ar + 2 * 4.9406564584124654e-324;
            fz_ctx("brent: root %.17g lo %.17g hi %.17g f_root %.17g tol %.17g iterations %.17g", r->root, r->lo, r->hi,
                   r->f_root, tol, r->iterations);
            /* slack: the rounding of the tolerance (relative, and absolute
               among subnormals) */
            FZ_REQUIRE(r->hi - r->lo <= tol * (1 + 8 * DBL_EPSILON) + 4 * 4.9406564584124654e-324,
                       "brent: GF_OK with a bracket wider than its tolerance");
        }
    }
    (void)who;
}

/* exact integral of the polynomial over [a, b], in long double, from its
   Taylor coefficients at a (no cancellation between two antiderivative
   values when the interval is short) */
static long double poly_int(const fn_ctx *c, double a, double b)
{
    long double d[6], h = (long double)b - (long double)a, s = 0;
    int i, k;
    for (k = 0; k <= c->deg; k++) {
        long double binom = 1, ap = 1, t = 0;
        /* d[k] = sum_{i >= k} C(i, k) c_i a^(i-k) */
        for (i = k; i <= c->deg; i++) {
            t += binom * (long double)c->c[i] * ap;
            binom = binom * (i + 1) / (i + 1 - k);
            ap *= a;
        }
        d[k] = t;
    }
    for (k = c->deg; k >= 0; k--) s = s * h + d[k] / (k + 1);
    return s * h;
}

static void check_quad(fn_ctx *c, double a, double b, int n, int panels, int st, double res)
{
    int bad = !(n == 4 || n == 8 || n == 16 || n == 32) || panels < 1 || panels > GF_QUAD_MAX_PANELS ||
              !fz_finite(a) || !fz_finite(b);
    fz_check(gfc_status(st));
    if (bad) FZ_REQUIRE(st == GF_EINVAL, "quad: bad n, panels or ends not GF_EINVAL");
    if (c->saw_nonfinite) FZ_REQUIRE(st == GF_EINVAL, "quad: f returned NaN/inf but not GF_EINVAL");
    FZ_REQUIRE(st == GF_OK || st == GF_EINVAL, "quad: status other than GF_OK / GF_EINVAL");
    if (st == GF_OK) {
        FZ_REQUIRE(fz_finite(res), "quad: GF_OK with a non-finite result");
        FZ_REQUIRE(c->calls == (long)panels * n, "quad: not n calls per panel");
        FZ_REQUIRE(!c->far_outside, "quad: f called outside [a, b] (beyond rounding)");
    } else {
        FZ_REQUIRE(fz_isnan(res), "quad: failure with a finite result");
    }
    /* exactness for polynomials of degree <= 2n - 1, on moderate numbers */
    if (st == GF_OK && c->kind == K_POLY && fabs(a) <= 1e3 && fabs(b) <= 1e3) {
        double m = 0, x = fmax(fabs(a), fabs(b)), xp = 1;
        int i, ok = 1;
        for (i = 0; i <= c->deg; i++) {
            if (!(fabs(c->c[i]) <= 1e6)) ok = 0;
            m += fabs(c->c[i]) * xp;
            xp *= x;
        }
        if (ok) {
            long double exact = poly_int(c, a, b);
            double err = fabs((double)((long double)res - exact));
            fz_ctx("quad: a %.17g b %.17g n %.17g panels %.17g result %.17g exact %.17g", a, b, n, panels, res,
                   (double)exact);
            FZ_REQUIRE(err <= 1e-12 * m * fabs(b - a) + 1e-300, "quad: polynomial of degree <= 2n - 1 not integrated exactly");
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_in in = {data, size};
    fn_ctx c;
    gf_root_result r;
    double a, b, x0, at, rt, res;
    int mi, st, n, panels;
    uint8_t sel;

    read_fn(&in, &c);
    a = read_end(&in);
    b = read_end(&in);
    at = read_tol(&in);
    rt = read_tol(&in);
    mi = read_iter(&in);
    sel = fz_u8(&in);
    x0 = (sel & 1) ? read_end(&in) : a + fz_frac(&in) * (b - a);

    /* Brent */
    fz_ctx("brent: kind %.17g a %.17g b %.17g abs_tol %.17g rel_tol %.17g max_iter %.17g", c.kind, a, b, at, rt, mi);
    /* (b - a overflowing once sent Brent to -inf: fuzz/corpus/fuzz_roots/regression-brent-bracket-overflow-*) */
    {
        reset(&c, a, b);
        memset(&r, 0x55, sizeof r);
        st = gf_root_brent(fn, &c, a, b, at, rt, mi, &r);
        check_root("brent", 1, &c, a, b, at, rt, mi, st, &r);
    }

    /* Newton (from x0) */
    fz_ctx("newton: kind %.17g a %.17g b %.17g x0 %.17g abs_tol %.17g max_iter %.17g", c.kind, a, b, x0, at, mi);
    /* (a + b overflowing once sent Newton to +inf: fuzz/corpus/fuzz_roots/regression-newton-bracket-overflow-*) */
    {
        reset(&c, a, b);
        memset(&r, 0x55, sizeof r);
        st = gf_root_newton(fdf, &c, x0, a, b, at, rt, mi, &r);
        check_root("newton", 0, &c, a, b, at, rt, mi, st, &r);
    }

    /* Gauss-Legendre */
    {
        static const int orders[8] = {4, 8, 16, 32, 4, 8, 0, 3};
        uint8_t q = fz_u8(&in);
        int raw = fz_int(&in);
        n = (q & 8) ? raw : orders[q & 7];
        raw = fz_int(&in);
        switch ((q >> 4) & 3) {
        case 0: case 1: panels = 1 + (raw & 63); break;
        case 2: panels = (raw >= 1 && raw <= GF_QUAD_MAX_PANELS) ? 1 + raw % 64 : raw; break;
        default: panels = (q & 64) ? GF_QUAD_MAX_PANELS + 1 + (raw & 0xffff) : -(raw & 0xffff); break;
        }
        if ((q & 128) && !(n == 4 || n == 8 || n == 16 || n == 32)) panels = 1 + (raw & 63);
        fz_ctx("quad: kind %.17g a %.17g b %.17g n %.17g panels %.17g", c.kind, a, b, n, panels, 0);
        reset(&c, a, b);
        c.slack += (panels > 0 && panels <= GF_QUAD_MAX_PANELS ? panels : 0) * 4.9406564584124654e-324;
        res = 7;
        st = gf_quad_gauss_legendre(fn, &c, a, b, n, panels, &res);
        check_quad(&c, a, b, n, panels, st, res);
        /* a > b flips the sign: the exactness check above, on [b, a] */
        if (st == GF_OK && c.kind == K_POLY) {
            double rev = 7;
            reset(&c, a, b);
            c.slack += panels * 4.9406564584124654e-324;
            st = gf_quad_gauss_legendre(fn, &c, b, a, n, panels, &rev);
            check_quad(&c, b, a, n, panels, st, rev);
        }
    }
    return 0;
}
