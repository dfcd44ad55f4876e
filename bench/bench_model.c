/* Speed of the flow model: gf_flow_solve (including ubar and u_surface),
 * gf_h_stop, gf_flow_at and gf_flow_mass_average, next to the independent
 * GSL-quadrature reference of tests/model_ref.h (GSL Bessel functions, Brent
 * roots, nested qag of Eq. (20) - what a straightforward implementation of
 * the paper costs).  Timing, not a test: `make bench` runs it.
 *
 * One run, the same random flows for every column: Pouliquen's system 1
 * (theoretical a1), alpha uniform in (alpha_min, alpha_max), h log-uniform
 * in [h_min(alpha) * 1.01, 1000].  Minimum over repetitions. */
#define _DEFAULT_SOURCE
#include <stdio.h>
#include <time.h>

#define GRANFLOW_IMPLEMENTATION
#include "granflow.h"
#include "model_ref.h"

#define NF 512

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double as[NF], hs[NF];
static volatile double sink;

int main(void)
{
    const double deg = 3.14159265358979323846 / 180.0;
    gf_material m;
    gf_limits L;
    unsigned long long s = 0x2545F4914F6CDD1Dull;
    double best[6] = {1e30, 1e30, 1e30, 1e30, 1e30, 1e30};
    int i, rep;
    gf_material_from_limits(20.7 * deg, 32.8 * deg, GF_A1_THEORY, &m);
    gf_flow_limits(&m, &L);
    for (i = 0; i < NF; i++) {
        gf_flow f;
        double u1, u2;
        s ^= s << 13; s ^= s >> 7; s ^= s << 17;
        u1 = (double)(s >> 11) / 9007199254740992.0;
        s ^= s << 13; s ^= s >> 7; s ^= s << 17;
        u2 = (double)(s >> 11) / 9007199254740992.0;
        as[i] = L.alpha_min + (L.alpha_max - L.alpha_min) * (0.02 + 0.96 * u1);
        gf_flow_solve(&m, as[i], 1e9, &f);
        hs[i] = f.h_min * 1.01 * pow(1000.0 / (f.h_min * 1.01), u2);
    }
    for (rep = 0; rep < 7; rep++) {
        double t0, acc = 0.0;
        int k, n = 20;
        t0 = now();
        for (k = 0; k < n; k++)
            for (i = 0; i < NF; i++) {
                gf_flow f;
                gf_flow_solve(&m, as[i], hs[i], &f);
                acc += f.ubar + f.u_surface;
            }
        best[0] = fmin(best[0], (now() - t0) / (n * NF) * 1e9);
        t0 = now();
        for (k = 0; k < n; k++)
            for (i = 0; i < NF; i++) {
                double h;
                gf_h_stop(&m, as[i], &h);
                acc += h;
            }
        best[1] = fmin(best[1], (now() - t0) / (n * NF) * 1e9);
        {
            gf_flow f;
            gf_flow_solve(&m, as[7], hs[7], &f);
            t0 = now();
            for (k = 0; k < n; k++)
                for (i = 0; i < NF; i++) {
                    gf_point p;
                    gf_flow_at(&f, f.h * (double)i / NF, &p);
                    acc += p.u;
                }
            best[2] = fmin(best[2], (now() - t0) / (n * NF) * 1e9);
            t0 = now();
            for (i = 0; i < 64; i++) {
                double um;
                gf_flow_solve(&m, as[i], hs[i], &f);
                gf_flow_mass_average(&f, &um);
                acc += um;
            }
            best[3] = fmin(best[3], (now() - t0) / 64 * 1e9);
        }
        {
            /* gf_friction at the (h, ubar) of the same flows */
            static double ub[NF];
            int q;
            for (q = 0; q < 64; q++) {
                gf_flow f2;
                gf_flow_solve(&m, as[q], hs[q], &f2);
                ub[q] = f2.ubar;
            }
            t0 = now();
            for (q = 0; q < 64; q++) {
                double mu;
                gf_friction(&m, hs[q], ub[q], &mu);
                acc += mu;
            }
            best[5] = fmin(best[5], (now() - t0) / 64 * 1e9);
        }
        sink = acc;
    }
    /* the reference: one pass over 32 of the flows (it is slow) */
    if (ref_init() == 0) {
        rmat M;
        double t0 = now(), acc = 0.0;
        ref_material(m.mu_e, m.e_eff, m.a1, "system 1", &M);
        for (i = 0; i < 32; i++) {
            rflow R;
            if (ref_constants(&M, as[i], &R) == 0 && ref_hmin(&R) == 0 && ref_flow(&R, hs[i]) == 0)
                acc += R.ubar + R.u_surface;
        }
        best[4] = (now() - t0) / 32 * 1e9;
        sink = acc;
        ref_free();
    }
    printf("Flow model, Pouliquen's system 1, %d random flows (alpha in the range, h from 1.01 h_min to 1000)\n\n", NF);
    printf("| call | ns per call |\n|:---|---:|\n");
    printf("| gf_flow_solve (ubar and u_surface included) | %.0f |\n", best[0]);
    printf("| gf_h_stop | %.1f |\n", best[1]);
    printf("| gf_flow_at (one height) | %.0f |\n", best[2]);
    printf("| gf_flow_solve + gf_flow_mass_average | %.0f |\n", best[3]);
    printf("| gf_friction (inverts ubar(alpha) at the flows' own (h, ubar)) | %.0f |\n", best[5]);
    printf("| GSL-quadrature reference, one flow (tests/model_ref.h) | %.0f |\n", best[4]);
    printf("\ngf_flow_solve is %.0fx faster than the GSL-quadrature reference.\n", best[4] / best[0]);
    return 0;
}
