/* libFuzzer harness: the flow model.
 *
 * Input: a material (fuzz_model.h: raw parameters, or gf_material_from_limits
 * from fuzzed angles, the paper's system, validity edges), an angle alpha
 * steered to alpha_min / alpha_max / alpha'_max +- a few ulps, a depth h
 * steered to h_stop / h_min +- a few ulps, heights z, a bumpy base and
 * units.  Calls gf_material_check, gf_flow_limits, gf_h_stop,
 * gf_h_stop_agitated, gf_flow_solve, gf_flow_at, gf_flow_profile,
 * gf_flow_mass_average, gf_flow_to_si and gf_velocity_scale, checks each
 * with tests/contract.h, and checks the status table of gf_flow_solve and
 * gf_h_stop against the limits gf_flow_limits reports (first match wins):
 *   invalid material, alpha outside (0, pi/2), h outside (0, GF_H_MAX]
 *   -> GF_EINVAL;
 *   alpha <= alpha_min -> GF_ESTOPS; alpha >= alpha_max -> GF_EACCEL;
 *   gf_h_stop: GF_OK exactly on (alpha_min, alpha'_max];
 *   the flow's h_stop is gf_h_stop's; h'_stop < h_stop.
 * A GF_OK flow is also altered (one field overwritten with a fuzzed
 * value): gf_flow_at, gf_flow_mass_average and gf_flow_to_si must then
 * return a status of the enum and, with GF_OK, finite outputs. */
#define GRANFLOW_IMPLEMENTATION
#include "../granflow.h"
#include "../tests/contract.h"
#include "fuzz_model.h"

static double fz_height(fz_in *in, const gf_flow *f)
{
    uint8_t sel = fz_u8(in);
    int k = fz_small(fz_u8(in));
    switch (sel & 7) {
    case 0: return fz_raw(in);
    case 1: return fz_frac(in) * f->h;
    case 2: return fz_ulps(f->b, k);
    case 3: return fz_ulps(f->h - f->ell, k);
    case 4: return fz_ulps(f->h, k);
    case 5: return fz_ulps(0.0, k);
    case 6: return fz_special(fz_u8(in));
    default: return f->b + fz_frac(in) * (f->h - f->ell - f->b);
    }
}

static void check_limits(const gf_material *m, gf_limits *lim, int *valid)
{
    int st = gf_flow_limits(m, lim), ck = gf_material_check(m);
    fz_ctx("gf_flow_limits(mu_e %.17g, e_eff %.17g, a1 %.17g)", m->mu_e, m->e_eff, m->a1, 0, 0, 0);
    fz_check(gfc_limits(st, lim));
    FZ_REQUIRE((st == GF_OK) == (ck == GF_OK), "gf_flow_limits and gf_material_check disagree");
    *valid = st == GF_OK;
}

static void check_h_stop(const gf_material *m, const gf_limits *lim, int valid, double alpha, double *hs_out)
{
    double hs = 7;
    int st = gf_h_stop(m, alpha, &hs);
    fz_ctx("gf_h_stop(mu_e %.17g, e_eff %.17g, a1 %.17g, alpha %.17g) = %.17g", m->mu_e, m->e_eff, m->a1, alpha, hs, 0);
    fz_check(gfc_h_stop(st, hs));
    if (alpha == FZ_HALF_PI) {
        /* the double nearest pi/2: either way */
    } else if (!valid || !(alpha > 0 && alpha < FZ_HALF_PI)) {
        FZ_REQUIRE(st == GF_EINVAL, "gf_h_stop: bad material or angle not GF_EINVAL");
    } else if (alpha <= lim->alpha_min) {
        FZ_REQUIRE(st == GF_ESTOPS, "gf_h_stop: alpha <= alpha_min not GF_ESTOPS");
    } else if (alpha > lim->alpha_max_basal) {
        FZ_REQUIRE(st == GF_EACCEL, "gf_h_stop: alpha > alpha'_max not GF_EACCEL");
    } else if (tan(alpha) <= fz_tan_min(m) * (1 + 4e-16)) {
        /* above alpha_min, but tan(alpha) within rounding of tan(alpha_min)
           (Eq. 24): m of Eq. (45) vanishes, the header counts it as stopping */
        FZ_REQUIRE(st == GF_OK || st == GF_ESTOPS, "gf_h_stop: alpha within rounding of alpha_min: not GF_OK/GF_ESTOPS");
    } else {
        FZ_REQUIRE(st == GF_OK, "gf_h_stop: alpha_min < alpha <= alpha'_max not GF_OK");
    }
    *hs_out = st == GF_OK ? hs : NAN;
}

static void check_agitated(fz_in *in, const gf_material *m, double alpha, double hs)
{
    gf_base base;
    uint8_t sel = fz_u8(in);
    double h2 = 7;
    int st, bad;
    if (sel & 1) {
        base.d_b = fz_raw(in);
        base.delta = fz_raw(in);
        base.e_w = fz_raw(in);
    } else {
        base.d_b = (sel & 2) ? fz_special(fz_u8(in)) : 2.0 * fz_frac(in);
        base.delta = (sel & 4) ? base.d_b : 2.0 * fz_frac(in);
        base.e_w = (sel & 8) ? fz_special(fz_u8(in)) : fz_frac(in);
    }
    st = gf_h_stop_agitated(m, alpha, &base, &h2);
    fz_ctx("gf_h_stop_agitated(alpha %.17g, d_b %.17g, delta %.17g, e_w %.17g) = %.17g (h_stop %.17g)", alpha,
           base.d_b, base.delta, base.e_w, h2, hs);
    fz_check(gfc_h_stop(st, h2));
    {
        double s = (1 - base.d_b + base.delta) / (1 + base.d_b);
        bad = !(base.d_b > 0 && fz_finite(base.d_b) && base.delta >= 0 && fz_finite(base.delta) && base.e_w >= 0 &&
                base.e_w < 1 && s > 0 && s <= 1);
    }
    if (bad) FZ_REQUIRE(st == GF_EINVAL, "gf_h_stop_agitated: bad base not GF_EINVAL");
    if (st == GF_OK && fz_finite(hs)) FZ_REQUIRE(h2 < hs, "gf_h_stop_agitated: h'_stop >= h_stop");
    if (fz_finite(hs) && !bad) FZ_REQUIRE(st == GF_OK, "gf_h_stop_agitated: not GF_OK where gf_h_stop is");
}

static void check_units(fz_in *in, const gf_flow *f)
{
    gf_units u;
    gf_flow_si si;
    uint8_t sel = fz_u8(in);
    double v;
    int st, good;
    if (sel & 1) {
        u.d = fz_raw(in);
        u.g = fz_raw(in);
        u.rho_s = fz_raw(in);
    } else {
        u.d = (sel & 2) ? fz_special(fz_u8(in)) : pow(10.0, -6.0 + 6.0 * fz_frac(in));
        u.g = (sel & 4) ? fz_special(fz_u8(in)) : 9.81;
        u.rho_s = (sel & 8) ? fz_special(fz_u8(in)) : 2500.0;
    }
    v = gf_velocity_scale(&u);
    fz_ctx("gf_velocity_scale(d %.17g, g %.17g) = %.17g", u.d, u.g, v, 0, 0, 0);
    good = u.d > 0 && fz_finite(u.d) && u.g > 0 && fz_finite(u.g);
    FZ_REQUIRE(good ? fz_finite(v) && v > 0 : fz_isnan(v), "gf_velocity_scale: not finite > 0 exactly for finite d, g > 0");
    memset(&si, 0x55, sizeof si);
    st = gf_flow_to_si(f, &u, &si);
    fz_ctx("gf_flow_to_si(status %.17g; d %.17g, g %.17g, rho_s %.17g): h %.17g mass_flux %.17g", f->status, u.d,
           u.g, u.rho_s, si.h, si.mass_flux);
    fz_check(gfc_status(st));
    if (f->status != GF_OK || !good || !(u.rho_s > 0 && fz_finite(u.rho_s)))
        FZ_REQUIRE(st == GF_EINVAL, "gf_flow_to_si: non-OK flow or bad units not GF_EINVAL");
    if (st == GF_OK) {
        FZ_REQUIRE(fz_finite(si.h) && si.h >= 0 && fz_finite(si.h_stop) && fz_finite(si.h_min) && fz_finite(si.b) &&
                       si.b >= 0 && fz_finite(si.ell) && fz_finite(si.u_b) && si.u_b >= 0 &&
                       fz_finite(si.u_surface) && fz_finite(si.ubar) && si.ubar >= 0 && fz_finite(si.flow_rate) &&
                       fz_finite(si.mass_flux) && si.mass_flux >= 0,
                   "gf_flow_to_si: GF_OK with a non-finite or negative SI value");
        /* lengths scale by d, velocities by sqrt(g d) */
        FZ_REQUIRE(fabs(si.h - f->h * u.d) <= 4 * DBL_EPSILON * si.h + 1e-300, "gf_flow_to_si: h != h d");
        FZ_REQUIRE(fabs(si.ubar - f->ubar * v) <= 8 * DBL_EPSILON * si.ubar + 1e-300,
                   "gf_flow_to_si: ubar != ubar sqrt(g d)");
    } else {
        FZ_REQUIRE(fz_isnan(si.h) && fz_isnan(si.h_stop) && fz_isnan(si.h_min) && fz_isnan(si.b) && fz_isnan(si.ell) &&
                       fz_isnan(si.u_b) && fz_isnan(si.u_surface) && fz_isnan(si.ubar) && fz_isnan(si.flow_rate) &&
                       fz_isnan(si.mass_flux),
                   "gf_flow_to_si: failure without NaN outputs");
    }
}

/* a GF_OK flow with one field overwritten: finite outputs or GF_EINVAL */
static void check_altered(fz_in *in, const gf_flow *f0)
{
    gf_flow g = *f0;
    gf_point p;
    gf_flow_si si;
    gf_units u = {1e-3, 9.81, 2500.0};
    double um = 7, z, v;
    uint8_t which = fz_u8(in);
    int st;
    gf_real *fields[] = {&g.material.mu_e, &g.material.e_eff, &g.material.a1, &g.alpha, &g.h,
                         &g.eta_core, &g.xi_core, &g.nu_core, &g.k, &g.ell, &g.m, &g.eta_b, &g.xi_b,
                         &g.h_stop, &g.h_min, &g.b, &g.u_b, &g.u_surface, &g.ubar, &g.ubar_ratio, &g.beta,
                         &g.flow_rate, &g.flux_error_surface, &g.flux_error_basal, &g.w_core, &g.w_surf,
                         &g.w1, &g.w2, &g.u_ell};
    int nf = (int)(sizeof fields / sizeof fields[0]);
    v = (which & 0x80) ? fz_special(fz_u8(in)) : fz_raw(in);
    if ((which & 0x7f) < nf) *fields[(which & 0x7f)] = v;
    else g.status = fz_int(in);
    z = fz_height(in, &g);
    /* (m h < 2 once read the basal tables out of bounds: fuzz/corpus/fuzz_flow/regression-altered-flow-mh-below-2-oob-read-*) */
    fz_ctx("altered flow: field %.17g = %.17g, z %.17g", (double)(which & 0x7f), v, z, 0, 0, 0);
    st = gf_flow_at(&g, z, &p);
    fz_check(gfc_status(st));
    if (st == GF_OK)
        FZ_REQUIRE(fz_finite(p.u) && fz_finite(p.w) && fz_finite(p.nu) && fz_finite(p.nu_smooth) && fz_finite(p.eta) &&
                       p.layer >= GF_LAYER_BASAL && p.layer <= GF_LAYER_SURFACE,
                   "gf_flow_at (altered flow): GF_OK with a non-finite output or a bad layer");
    st = gf_flow_mass_average(&g, &um);
    fz_check(gfc_status(st));
    if (st == GF_OK) FZ_REQUIRE(fz_finite(um), "gf_flow_mass_average (altered flow): GF_OK with a non-finite result");
    st = gf_flow_to_si(&g, &u, &si);
    fz_check(gfc_status(st));
    if (st == GF_OK)
        FZ_REQUIRE(fz_finite(si.h) && fz_finite(si.h_stop) && fz_finite(si.h_min) && fz_finite(si.b) && fz_finite(si.ell) &&
                       fz_finite(si.u_b) && fz_finite(si.u_surface) && fz_finite(si.ubar) && fz_finite(si.flow_rate) &&
                       fz_finite(si.mass_flux),
                   "gf_flow_to_si (altered flow): GF_OK with a non-finite output");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_in in = {data, size};
    gf_material m;
    gf_limits lim;
    gf_flow f;
    double alpha, h, hs_fn, hs, hm, um;
    int valid, st, i;

    fz_material(&in, &m);
    check_limits(&m, &lim, &valid);
    alpha = fz_alpha(&in, valid ? &lim : NULL);
    check_h_stop(&m, &lim, valid, alpha, &hs_fn);
    check_agitated(&in, &m, alpha, hs_fn);

    fz_depth_scale(&m, alpha, &hs, &hm);
    h = fz_depth(&in, hs, hm);

    /* the solve and its status table */
    memset(&f, 0x55, sizeof f);
    st = gf_flow_solve(&m, alpha, h, &f);
    fz_ctx("gf_flow_solve(mu_e %.17g, e_eff %.17g, a1 %.17g, alpha %.17g, h %.17g): status %.17g", m.mu_e, m.e_eff,
           m.a1, alpha, h, st);
    fz_check(gfc_flow(&m, alpha, h, st, &f));
    if (alpha == FZ_HALF_PI) {
        /* the double nearest pi/2 (6e-17 below it): the library may count
           it as outside (0, pi/2) */
    } else if (!valid || !(alpha > 0 && alpha < FZ_HALF_PI) || !(h > 0 && h <= FZ_H_MAX)) {
        FZ_REQUIRE(st == GF_EINVAL, "gf_flow_solve: bad input not GF_EINVAL");
    } else if (alpha <= lim.alpha_min) {
        FZ_REQUIRE(st == GF_ESTOPS, "gf_flow_solve: alpha <= alpha_min not GF_ESTOPS");
    } else if (alpha >= lim.alpha_max) {
        FZ_REQUIRE(st == GF_EACCEL, "gf_flow_solve: alpha >= alpha_max not GF_EACCEL");
        /* h_stop is set exactly where alpha <= alpha'_max */
        FZ_REQUIRE(fz_finite(f.h_stop) == (alpha <= lim.alpha_max_basal), "gf_flow_solve: GF_EACCEL with h_stop set wrongly");
    } else if (tan(alpha) >= fz_tan_max(&m) * (1 - 4e-16)) {
        /* alpha below alpha_max, but tan(alpha) within rounding of tan(alpha_max)
           = sqrt(a1 a3)/4 (Eq. 26): k of Eq. (31) vanishes, the header
           counts it as alpha >= alpha_max */
        FZ_REQUIRE(st == GF_EACCEL || st == GF_OK || st == GF_ESTOPS || st == GF_ESHALLOW,
                   "gf_flow_solve: alpha within rounding of alpha_max: not a documented status");
    } else {
        FZ_REQUIRE(st != GF_EINVAL && st != GF_EACCEL, "gf_flow_solve: alpha_min < alpha < alpha_max, valid h, but GF_EINVAL/GF_EACCEL");
        FZ_REQUIRE(st != GF_ENOCONV, "gf_flow_solve: GF_ENOCONV (header: not observed on the validation set)");
        /* h <= h_stop, or alpha at alpha_min to rounding (tan alpha rounds to
           tan alpha_min: m = 0, only the inputs set) */
        if (st == GF_ESTOPS)
            FZ_REQUIRE(h <= f.h_stop || (fz_isnan(f.h_stop) && tan(alpha) <= fz_tan_min(&m) * (1 + 4e-16)),
                       "gf_flow_solve: GF_ESTOPS with h > h_stop");
        if (st == GF_OK || st == GF_ESHALLOW) FZ_REQUIRE(h > f.h_stop, "gf_flow_solve: flow with h <= h_stop");
    }
    if (fz_finite(f.h_stop) && fz_finite(hs_fn))
        FZ_REQUIRE(fz_same(f.h_stop, hs_fn), "gf_flow_solve's h_stop differs from gf_h_stop's");

    /* heights */
    for (i = 0; i < 3; i++) {
        gf_point p;
        double z = fz_height(&in, &f);
        memset(&p, 0x55, sizeof p);
        st = gf_flow_at(&f, z, &p);
        fz_ctx("gf_flow_at(alpha %.17g, h %.17g, z %.17g) flow status %.17g b %.17g h-ell %.17g", alpha, h, z, f.status,
               f.b, f.h - f.ell);
        fz_check(gfc_point(&f, z, st, &p));
        if (f.status == GF_OK && z >= 0 && z <= f.h) FZ_REQUIRE(st == GF_OK, "gf_flow_at: z in [0, h] of a GF_OK flow refused");
        if (f.status != GF_OK) FZ_REQUIRE(st == GF_EINVAL, "gf_flow_at: not GF_EINVAL for a failed flow");
    }
    {
        gf_point ps[8];
        double zs[8];
        uint8_t b = fz_u8(&in);
        int n = (b & 0x80) ? ((b & 0x40) ? INT_MIN : -(int)(b & 3)) : (int)(b & 7) + 1, k, first = -1;
        for (k = 0; k < 8; k++) zs[k] = k < n ? fz_height(&in, &f) : 0.0;
        st = gf_flow_profile(&f, n, zs, ps);
        fz_ctx("gf_flow_profile(alpha %.17g, h %.17g, n %.17g)", alpha, h, n, 0, 0, 0);
        fz_check(gfc_status(st));
        if (n < 0) FZ_REQUIRE(st == GF_EINVAL, "gf_flow_profile: n < 0 not GF_EINVAL");
        for (k = 0; k < n && first < 0; k++) {
            gf_point p;
            int sk = gf_flow_at(&f, zs[k], &p);
            if (sk != GF_OK) first = k;
            else {
                fz_ctx("gf_flow_profile(alpha %.17g, h %.17g, n %.17g): point %.17g z %.17g", alpha, h, n, k, zs[k], 0);
                FZ_REQUIRE(fz_same(p.z, ps[k].z) && fz_same(p.u, ps[k].u) && fz_same(p.w, ps[k].w) &&
                               fz_same(p.nu, ps[k].nu) && fz_same(p.nu_smooth, ps[k].nu_smooth) &&
                               fz_same(p.eta, ps[k].eta) && p.layer == ps[k].layer,
                           "gf_flow_profile: a point differs from gf_flow_at's");
            }
        }
        if (n >= 0) FZ_REQUIRE((first < 0) == (st == GF_OK), "gf_flow_profile: status is not the first non-OK point's");
    }

    /* mass average and units */
    um = 7;
    st = gf_flow_mass_average(&f, &um);
    fz_ctx("gf_flow_mass_average(alpha %.17g, h %.17g): %.17g (u_surface %.17g)", alpha, h, um, f.u_surface, 0, 0);
    if (f.status == GF_OK) {
        fz_check(gfc_positive(st, um, "gf_flow_mass_average: not finite > 0"));
        FZ_REQUIRE(st == GF_OK, "gf_flow_mass_average: a GF_OK flow refused");
        FZ_REQUIRE(um <= f.u_surface * (1 + 4 * DBL_EPSILON), "gf_flow_mass_average: above u_surface");
    } else {
        FZ_REQUIRE(st == GF_EINVAL && fz_isnan(um), "gf_flow_mass_average: a failed flow not GF_EINVAL with NaN");
    }
    check_units(&in, &f);

    if (f.status == GF_OK && in.n > 0) check_altered(&in, &f);
    return 0;
}
