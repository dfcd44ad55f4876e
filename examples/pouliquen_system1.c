/* Pouliquen's system 1 (Louge 2003, Table I, Figs. 5-6): limiting angles,
 * h_stop(alpha), the three-layer threshold h_min = ell + b, and the scaled
 * depth-averaged velocity ubar / (h/d)^1.5 over the range of angles, for the
 * theoretical a1 and for a1 = 1.5.
 *
 *   make run        (builds and runs this program)
 *
 * Everything is dimensionless: lengths in grain diameters d, velocities in
 * sqrt(g d).  The only file needed is granflow.h. */
#include <stdio.h>

#define GRANFLOW_IMPLEMENTATION
#include "granflow.h"

#define DEG (3.14159265358979323846 / 180.0)

static int report(double a1)
{
    gf_material mat;
    gf_limits lim;
    double alpha;
    int st = gf_material_from_limits(20.7 * DEG, 32.8 * DEG, a1, &mat);
    if (st != GF_OK) {
        fprintf(stderr, "material: %s\n", gf_strerror(st));
        return 1;
    }
    gf_flow_limits(&mat, &lim);
    printf("a1 = %.4f: mu_E = %.3f, e_eff = %.3f (Eqs. 52-53)\n", a1, mat.mu_e, mat.e_eff);
    printf("  alpha_min = %.2f deg, alpha_max = %.2f deg, basal flows up to %.2f deg\n",
           lim.alpha_min / DEG, lim.alpha_max / DEG, lim.alpha_max_basal / DEG);
    printf("  %6s %8s %8s %10s %10s %10s %10s\n", "alpha", "h_stop", "h_min", "ubar/h^1.5",
           "", "", "beta");
    printf("  %6s %8s %8s %10s %10s %10s %10s\n", "[deg]", "", "=ell+b", "h=10", "h=40", "h=1000",
           "h=40");
    for (alpha = 21.0; alpha <= 32.51; alpha += 0.5) {
        gf_flow f10, f40, fdeep;
        double hs;
        int s1, s2, s3;
        gf_h_stop(&mat, alpha * DEG, &hs);
        s1 = gf_flow_solve(&mat, alpha * DEG, 10.0, &f10);
        s2 = gf_flow_solve(&mat, alpha * DEG, 40.0, &f40);
        s3 = gf_flow_solve(&mat, alpha * DEG, 1000.0, &fdeep);
        printf("  %6.2f %8.3f %8.3f", alpha, hs, f40.h_min);
        if (s1 == GF_OK) printf(" %10.5f", f10.ubar_ratio); else printf(" %10s", "-");
        if (s2 == GF_OK) printf(" %10.5f", f40.ubar_ratio); else printf(" %10s", "-");
        if (s3 == GF_OK) printf(" %10.5f", fdeep.ubar_ratio); else printf(" %10s", "-");
        if (s2 == GF_OK) printf(" %10.4f\n", f40.beta); else printf(" %10s\n", "-");
    }
    return 0;
}

int main(void)
{
    printf("Pouliquen's system 1 (d = d_b = 0.5 mm), model of Louge (2003)\n\n");
    if (report(GF_A1_THEORY)) return 1;
    printf("\n");
    return report(1.5);
}
