/* Inputs for the model harnesses (fuzz_flow.c, fuzz_inverse.c): a material,
 * an angle and a depth read from the fuzzer's bytes, either raw (any bit
 * pattern) or steered by a selector byte to the interesting places: the
 * paper's system, the material's limiting angles alpha_min, alpha_max,
 * alpha'_max and its depths h_stop(alpha), h_min(alpha), each +- a few
 * floating-point steps (nextafter), and the edges of the material's
 * validity (2 mu_E -> sqrt(a1 a3), e_eff -> 0 or 1, angles -> 0 or 90 deg). */
#ifndef FZ_MODEL_H
#define FZ_MODEL_H

#include "fuzz_common.h"

#define FZ_DEG (3.14159265358979323846 / 180.0)
#define FZ_HALF_PI 1.5707963267948966

/* the deepest flow the header accepts (GF_H_MAX; DBL_MAX before it had one) */
#ifdef GF_H_MAX
#define FZ_H_MAX ((double)GF_H_MAX)
#else
#define FZ_H_MAX DBL_MAX
#endif

/* the paper's system (Pouliquen's system 1): 20.7 and 32.8 degrees */
#define FZ_PAPER_AMIN (20.7 * FZ_DEG)
#define FZ_PAPER_AMAX (32.8 * FZ_DEG)
#define FZ_PAPER_A1 1.1390305137971455

static double fz_a1(fz_in *in)
{
    uint8_t m = fz_u8(in);
    switch (m & 3) {
    case 0: return FZ_PAPER_A1;
    case 1: return fz_raw(in);
    case 2: return 3.0 * fz_frac(in);
    default: return fz_ulps(FZ_PAPER_A1, fz_small(m >> 2));
    }
}

/* A material (mode in the selector byte; how it was made is printed with a
   failure).  Returns the status of gf_material_from_limits when it made
   the material, else -1. */
static int fz_material(fz_in *in, gf_material *m)
{
    uint8_t sel = fz_u8(in);
    double amin, amax, a1;
    int st = -1;
    switch (sel & 7) {
    case 0: /* raw parameters */
        m->mu_e = fz_raw(in);
        m->e_eff = fz_raw(in);
        m->a1 = fz_raw(in);
        return -1;
    case 1: /* raw angles */
        amin = fz_raw(in);
        amax = fz_raw(in);
        a1 = fz_a1(in);
        break;
    case 2: /* angles anywhere in (0, 90) deg, ordered */
        amin = fz_frac(in) * FZ_HALF_PI;
        amax = amin + fz_frac(in) * (FZ_HALF_PI - amin);
        a1 = fz_a1(in);
        break;
    case 3: { /* the paper's system, each angle moved by a few ulps */
        uint8_t k = fz_u8(in);
        amin = fz_ulps(FZ_PAPER_AMIN, fz_small(k));
        amax = fz_ulps(FZ_PAPER_AMAX, fz_small((uint8_t)(k >> 4)));
        a1 = (sel & 8) ? fz_a1(in) : FZ_PAPER_A1;
        break;
    }
    case 4: { /* extreme angles: nearly equal, near 0, near 90 deg */
        uint8_t k = fz_u8(in);
        double f = fz_frac(in);
        switch (k & 3) {
        case 0: amin = f * FZ_HALF_PI; amax = fz_ulps(amin, 1 + (k >> 2)); break;
        case 1: amin = ldexp(f, -(int)(k >> 2) * 16); amax = amin + fz_frac(in) * FZ_HALF_PI; break;
        case 2: amin = f * FZ_HALF_PI; amax = fz_ulps(FZ_HALF_PI, -(1 + (k >> 2))); break;
        default: amin = fz_ulps(FZ_PAPER_AMIN, -(int)(k >> 2)); amax = FZ_HALF_PI * (1 - ldexp(f, -40)); break;
        }
        a1 = fz_a1(in);
        break;
    }
    case 5: /* special values in each parameter */
        m->mu_e = (sel & 8) ? fz_special(fz_u8(in)) : fz_raw(in);
        m->e_eff = (sel & 16) ? fz_special(fz_u8(in)) : fz_frac(in);
        m->a1 = (sel & 32) ? fz_special(fz_u8(in)) : FZ_PAPER_A1;
        return -1;
    case 6: /* physical ranges */
        m->mu_e = 2.0 * fz_frac(in);
        m->e_eff = fz_frac(in);
        m->a1 = fz_a1(in);
        return -1;
    default: { /* the validity edge 2 mu_E = sqrt(a1 a3), a3 = 24 (1 - e) / sqrt(pi) */
        uint8_t k = fz_u8(in);
        m->e_eff = fz_frac(in);
        m->a1 = fz_a1(in);
        m->mu_e = fz_ulps(0.5 * sqrt(m->a1 * 24.0 * (1.0 - m->e_eff) / 1.7724538509055159), fz_small(k));
        return -1;
    }
    }
    st = gf_material_from_limits(amin, amax, a1, m);
    fz_ctx("gf_material_from_limits(%.17g, %.17g, %.17g)", amin, amax, a1, 0, 0, 0);
    fz_check(gfc_material(st, m));
    if (st != GF_OK) {
        /* then the material is garbage: fall back to raw parameters from
           the angles, so that an invalid material is exercised too */
        m->mu_e = amin;
        m->e_eff = amax;
        m->a1 = a1;
    }
    return st;
}


/* tan(alpha_min) and tan(alpha_max) of Eqs. (24), (26), with a3 of Eq. (18):
   angles whose tan rounds to these are at the limits for the library */
static double fz_tan_max(const gf_material *m)
{
    return 0.25 * sqrt(m->a1 * 24.0 * (1.0 - m->e_eff) / 1.7724538509055159);
}
static double fz_tan_min(const gf_material *m)
{
    double A = m->a1 * 24.0 * (1.0 - m->e_eff) / 1.7724538509055159;
    return m->mu_e / (1.0 + 4.0 * m->mu_e * m->mu_e / A);
}

/* An angle; lim is NULL when the material has no limits. */
static double fz_alpha(fz_in *in, const gf_limits *lim)
{
    uint8_t sel = fz_u8(in);
    int k = fz_small(fz_u8(in));
    if (!lim && (sel & 7) >= 1 && (sel & 7) <= 4) sel = 5;
    switch (sel & 7) {
    case 0: return fz_raw(in);
    case 1: return fz_ulps(lim->alpha_min, k);
    case 2: return fz_ulps(lim->alpha_max, k);
    case 3: return fz_ulps(lim->alpha_max_basal, k);
    case 4: { /* inside (alpha_min, alpha_max), often very near an end */
        double f = fz_frac(in);
        if (sel & 8) f = pow(f, 8.0);
        return (sel & 16) ? lim->alpha_max - f * (lim->alpha_max - lim->alpha_min)
                          : lim->alpha_min + f * (lim->alpha_max - lim->alpha_min);
    }
    case 5: return fz_frac(in) * FZ_HALF_PI;
    case 6: return fz_special(fz_u8(in));
    default: return lim ? lim->alpha_max + fz_frac(in) * (lim->alpha_max_basal - lim->alpha_max) : fz_raw(in);
    }
}

/* A depth; hs, hm are h_stop(alpha) and h_min(alpha) (NaN when unknown). */
static double fz_depth(fz_in *in, double hs, double hm)
{
    uint8_t sel = fz_u8(in);
    int k = fz_small(fz_u8(in));
    if (!fz_finite(hs) && ((sel & 7) == 1 || (sel & 7) == 3)) sel = 4;
    if (!fz_finite(hm) && ((sel & 7) == 2 || (sel & 7) == 7)) sel = 4;
    switch (sel & 7) {
    case 0: return fz_raw(in);
    case 1: return fz_ulps(hs, k);
    case 2: return fz_ulps(hm, k);
    case 3: return hs * (1.0 + pow(fz_frac(in), 4.0) * (sel & 8 ? 1.0 : 10.0));
    case 4: return exp(-7.0 + 30.0 * fz_frac(in)); /* 1e-3 .. 1e10 */
    case 5: return fz_special(fz_u8(in));
    case 6: return (sel & 8) ? fz_ulps(FZ_H_MAX, k) : 1.0 + 99.0 * fz_frac(in);
    default: return hm * (1.0 + pow(fz_frac(in), 4.0) * (sel & 8 ? 1e-6 : 100.0));
    }
}

/* h_stop(alpha) and h_min(alpha) as gf_flow_solve reports them (NaN when
   the flow at that angle has none) */
static void fz_depth_scale(const gf_material *m, double alpha, double *hs, double *hm)
{
    gf_flow f;
    gf_flow_solve(m, alpha, 1e6, &f);
    *hs = f.h_stop;
    *hm = f.h_min;
}

#endif
