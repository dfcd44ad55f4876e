/* libFuzzer harness: the special functions.
 *
 * Input: records of 13 bytes, each  x (8 bytes, any bit pattern),
 * s (4 bytes, the index of a zero), flags (1 byte: which outputs
 * gf_bessel_jy01 gets, and whether x is replaced by a special value).
 * For each record every Bessel function, gf_bessel_jy01, the zeros,
 * gf_g12 / gf_nu_from_pressure and gf_strerror are called and the special
 * values the header documents are checked:
 *   NaN -> NaN; J0(+-inf) = J1(+-inf) = 0; |J0| <= 1, |J1| <= 0.5819;
 *   J0, I0, I0s even and J1, I1, I1s odd (bitwise); Y(0) = -inf,
 *   Y(x < 0) = NaN, Y(+inf) = 0, Y finite on (0, inf) except Y1 -> -inf below
 *   2/(pi DBL_MAX); I0 >= 1, I finite below |x| = 713.98 and +-inf above
 *   713.99; scaled forms in [0, 1], |I1s| <= I0s, 0 at +-inf, and
 *   I = e^|x| I_scaled; the Wronskian J1 Y0 - J0 Y1 = 2/(pi x);
 *   gf_bessel_jy01 == the separate functions bitwise, GF_EINVAL with NaN
 *   outputs for NaN or x < 0; zeros NaN for s < 1, else finite, increasing,
 *   interlaced (j0,s < j1,s < j0,s+1), near (s -+ 1/4) pi and J(zero) ~ 0. */
#define GRANFLOW_IMPLEMENTATION
#include "../granflow.h"
#include "../tests/contract.h"
#include "fuzz_common.h"

#define PI 3.14159265358979323846

static void check_x(double x, uint8_t flags)
{
    double ax = fabs(x);
    double j0 = gf_bessel_j0(x), j1 = gf_bessel_j1(x), y0 = gf_bessel_y0(x), y1 = gf_bessel_y1(x);
    double i0 = gf_bessel_i0(x), i1 = gf_bessel_i1(x);
    double i0s = gf_bessel_i0_scaled(x), i1s = gf_bessel_i1_scaled(x);
    double a = 7, b = 7, c = 7, d = 7;
    int st;

    fz_ctx("x = %.17g (J0 %.17g J1 %.17g Y0 %.17g Y1 %.17g I0 %.17g)", x, j0, j1, y0, y1, i0);
    if (fz_isnan(x)) {
        FZ_REQUIRE(fz_isnan(j0) && fz_isnan(j1) && fz_isnan(y0) && fz_isnan(y1) && fz_isnan(i0) &&
                       fz_isnan(i1) && fz_isnan(i0s) && fz_isnan(i1s),
                   "Bessel: NaN in, not NaN out");
    } else {
        double mx = -x;
        /* J: bounded, finite, parity */
        FZ_REQUIRE(fz_finite(j0) && fabs(j0) <= 1.0, "J0 not finite with |J0| <= 1");
        FZ_REQUIRE(fz_finite(j1) && fabs(j1) <= 0.5819, "J1 not finite with |J1| <= 0.5819");
        if (ax == HUGE_VAL) FZ_REQUIRE(j0 == 0 && j1 == 0, "J(+-inf) != 0");
        FZ_REQUIRE(fz_same(gf_bessel_j0(mx), j0), "J0(-x) != J0(x) (bitwise)");
        FZ_REQUIRE(fz_same(gf_bessel_j1(mx), -j1), "J1(-x) != -J1(x) (bitwise)");
        if (ax < 2.3) FZ_REQUIRE(j0 > 0, "J0 <= 0 below its first zero 2.4048");
        if (ax > 0 && ax < 3.8) /* J1 ~ x/2 underflows to 0 at the smallest subnormal */
            FZ_REQUIRE(j1 != 0 ? (j1 > 0) == (x > 0) : ax < 1e-300, "J1 without the sign of x below 3.8317");
        /* Y */
        if (x < 0) {
            FZ_REQUIRE(fz_isnan(y0) && fz_isnan(y1), "Y(x < 0) not NaN");
        } else if (x == 0) {
            FZ_REQUIRE(y0 == -HUGE_VAL && y1 == -HUGE_VAL, "Y(0) != -inf");
        } else if (x == HUGE_VAL) {
            FZ_REQUIRE(y0 == 0 && y1 == 0, "Y(+inf) != 0");
        } else {
            FZ_REQUIRE(fz_finite(y0), "Y0 not finite on (0, inf)");
            /* Y1 ~ -2/(pi x) overflows below 2/(pi DBL_MAX) = 3.5404e-309 */
            if (x > 3.5405e-309) FZ_REQUIRE(fz_finite(y1), "Y1 not finite above 2/(pi DBL_MAX)");
            else FZ_REQUIRE(fz_finite(y1) || y1 == -HUGE_VAL, "Y1 neither finite nor -inf near 0");
            if (x < 0.85) FZ_REQUIRE(y0 < 0, "Y0 >= 0 below its first zero 0.8936");
            if (x < 2.1) FZ_REQUIRE(y1 < 0, "Y1 >= 0 below its first zero 2.1971");
            /* Wronskian J1 Y0 - J0 Y1 = 2 / (pi x), on the verified range */
            if (x >= 1e-300 && x <= 1e4 && fz_finite(y1)) {
                double w = j1 * y0 - j0 * y1, ref = 2.0 / (PI * x);
                FZ_REQUIRE(fabs(w - ref) <= 1e-12 * ref, "Wronskian J1 Y0 - J0 Y1 != 2/(pi x) to 1e-12");
            }
        }
        /* I */
        FZ_REQUIRE(fz_same(gf_bessel_i0(mx), i0), "I0(-x) != I0(x) (bitwise)");
        FZ_REQUIRE(fz_same(gf_bessel_i1(mx), -i1), "I1(-x) != -I1(x) (bitwise)");
        FZ_REQUIRE(fz_same(gf_bessel_i0_scaled(mx), i0s), "I0s(-x) != I0s(x) (bitwise)");
        FZ_REQUIRE(fz_same(gf_bessel_i1_scaled(mx), -i1s), "I1s(-x) != -I1s(x) (bitwise)");
        FZ_REQUIRE(i0 >= 1.0, "I0 < 1");
        FZ_REQUIRE(x == 0 ? i1 == 0 : ((i1 > 0) == (x > 0) || (ax < 1e-300 && i1 == 0)),
                   "I1 without the sign of x");
        if (ax <= 713.98) FZ_REQUIRE(fz_finite(i0) && fz_finite(i1), "I not finite below |x| = 713.98");
        if (ax >= 713.99) FZ_REQUIRE(i0 == HUGE_VAL && fabs(i1) == HUGE_VAL, "I not +-inf above |x| = 713.99");
        FZ_REQUIRE(i0s > 0 ? i0s <= 1.0 : (i0s == 0 && ax == HUGE_VAL), "I0s outside (0, 1] (0 only at inf)");
        FZ_REQUIRE(fabs(i1s) <= i0s * (1 + 1.5e-15), "|I1s| > I0s by more than their 3-ulp accuracy");
        if (ax == HUGE_VAL) FZ_REQUIRE(i0s == 0 && i1s == 0, "scaled I(+-inf) != 0");
        if (ax <= 700.0) {
            double e = exp(ax);
            FZ_REQUIRE(fabs(i0 - e * i0s) <= 2e-14 * i0, "I0 != e^|x| I0_scaled to 2e-14");
            FZ_REQUIRE(fabs(i1 - e * i1s) <= 2e-14 * fabs(i1) + 4.9406564584124654e-324, "I1 != e^|x| I1_scaled to 2e-14");
        }
    }

    /* gf_bessel_jy01 with the outputs flags & 15 selects */
    {
        double *pj0 = (flags & 1) ? &a : NULL, *py0 = (flags & 2) ? &b : NULL;
        double *pj1 = (flags & 4) ? &c : NULL, *py1 = (flags & 8) ? &d : NULL;
        st = gf_bessel_jy01(x, pj0, py0, pj1, py1);
        fz_check(gfc_status(st));
        if (fz_isnan(x) || x < 0) {
            FZ_REQUIRE(st == GF_EINVAL, "jy01: NaN or x < 0 not GF_EINVAL");
            FZ_REQUIRE((!pj0 || fz_isnan(a)) && (!py0 || fz_isnan(b)) && (!pj1 || fz_isnan(c)) && (!py1 || fz_isnan(d)),
                       "jy01: GF_EINVAL with a finite output");
        } else {
            FZ_REQUIRE(st == GF_OK, "jy01: x >= 0 not GF_OK");
            FZ_REQUIRE((!pj0 || fz_same(a, j0)) && (!py0 || fz_same(b, y0)) && (!pj1 || fz_same(c, j1)) &&
                           (!py1 || fz_same(d, y1)),
                       "jy01: differs from the separate functions (bitwise)");
        }
    }
}

static void check_zeros(int s)
{
    double z0 = gf_bessel_j0_zero(s), z1 = gf_bessel_j1_zero(s);
    fz_ctx("s = %.17g (j0 zero %.17g, j1 zero %.17g)", (double)s, z0, z1, 0, 0, 0);
    if (s < 1) {
        FZ_REQUIRE(fz_isnan(z0) && fz_isnan(z1), "zero of index s < 1 not NaN");
        return;
    }
    FZ_REQUIRE(fz_finite(z0) && fz_finite(z1), "zero not finite");
    FZ_REQUIRE(z0 < z1, "zeros not interlaced: j0,s >= j1,s");
    FZ_REQUIRE(fabs(z0 - ((double)s - 0.25) * PI) < 0.1, "j0,s not within 0.1 of (s - 1/4) pi");
    FZ_REQUIRE(fabs(z1 - ((double)s + 0.25) * PI) < 0.1, "j1,s not within 0.1 of (s + 1/4) pi");
    if (s < INT_MAX) {
        double n0 = gf_bessel_j0_zero(s + 1);
        FZ_REQUIRE(z1 < n0, "zeros not interlaced: j1,s >= j0,s+1");
    }
    if (z1 <= 1e4) {
        /* within 1 ulp of the zero: |J| <= slope * ulp + J's own error */
        double env = sqrt(2.0 / (PI * z0)), u0 = nextafter(z0, HUGE_VAL) - z0;
        double env1 = sqrt(2.0 / (PI * z1)), u1 = nextafter(z1, HUGE_VAL) - z1;
        FZ_REQUIRE(fabs(gf_bessel_j0(z0)) <= (1.5 * u0 + 8e-16) * fmin(1.0, env), "|J0(j0,s)| above 1 ulp of slope");
        FZ_REQUIRE(fabs(gf_bessel_j1(z1)) <= (1.5 * u1 + 8e-16) * fmin(1.0, env1), "|J1(j1,s)| above 1 ulp of slope");
    }
}

static void check_nu(double y)
{
    double nu = 7, g;
    int st = gf_nu_from_pressure(y, &nu);
    fz_ctx("y = %.17g (nu %.17g)", y, nu, 0, 0, 0, 0);
    fz_check(gfc_status(st));
    if (y >= 0) {
        FZ_REQUIRE(st == GF_OK, "gf_nu_from_pressure: y >= 0 not GF_OK");
        FZ_REQUIRE(nu >= 0 && (nu < GFC_NU_C || (y == HUGE_VAL && nu <= GFC_NU_C)),
                   "gf_nu_from_pressure: nu outside [0, nu_c)");
    } else {
        FZ_REQUIRE(st == GF_EINVAL && fz_isnan(nu), "gf_nu_from_pressure: NaN or y < 0 without GF_EINVAL and NaN");
    }
    /* y read as a volume fraction: g12, and the round trip nu -> y -> nu */
    g = gf_g12(y);
    fz_ctx("nu = %.17g (g12 %.17g)", y, g, 0, 0, 0, 0);
    if (y >= 0 && y < GFC_NU_C) {
        double back = 7, p = y * y * g;
        FZ_REQUIRE(fz_finite(g) && g >= 1, "g12 not finite >= 1 on [0, nu_c)");
        if (fz_finite(p)) {
            st = gf_nu_from_pressure(p, &back);
            fz_ctx("nu = %.17g (g12 %.17g, y = nu^2 g12 %.17g, back %.17g)", y, g, p, back, 0, 0);
            FZ_REQUIRE(st == GF_OK && fabs(back - y) <= 1e-12, "gf_nu_from_pressure(nu^2 g12(nu)) != nu to 1e-12");
        }
    } else {
        FZ_REQUIRE(fz_isnan(g), "g12 outside [0, nu_c) not NaN");
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_in in = {data, size};
    int rec = 0;
    /* records until the input ends (at least one, up to 64) */
    do {
        double x = fz_raw(&in);
        int s = fz_int(&in);
        uint8_t flags = fz_u8(&in);
        if (flags & 0x80) x = fz_special((uint8_t)(flags >> 4)) * (flags & 0x40 ? -1.0 : 1.0);
        check_x(x, flags);
        /* zeros: the raw index, or a small one (the accurate range) */
        check_zeros(flags & 0x10 ? s % 4000 : s);
        check_nu(x);
        {
            const char *msg = gf_strerror(s);
            fz_ctx("status %.17g", (double)s, 0, 0, 0, 0, 0);
            FZ_REQUIRE(msg != NULL && msg[0] != '\0', "gf_strerror: NULL or empty");
        }
    } while (in.n > 0 && ++rec < 64);
    return 0;
}
