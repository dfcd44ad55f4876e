/* granflow.h - steady dense granular flows down bumpy inclines, one header.
 *
 * ABOUT
 *   granflow predicts steady, fully developed (SFD) dense granular flows down
 *   bumpy inclines with the model of M. Y. Louge, "Model for dense granular
 *   flows down bumpy inclines", Phys. Rev. E 67, 061303 (2003).  Equation
 *   numbers (1)-(56) in comments refer to that paper.  It carries its own
 *   Bessel functions J0 J1 Y0 Y1 I0 I1 (the model's solutions, Eqs. 32, 34,
 *   42, 46, 48-51, 56), their zeros, bracketed and safeguarded root finders
 *   and Gauss-Legendre quadrature.
 *
 *   C99, libm only, no allocation, no writable global state: every function
 *   is reentrant and may be called from several threads at once.
 *
 * USAGE
 *   In exactly one C or C++ file:
 *       #define GRANFLOW_IMPLEMENTATION
 *       #include "granflow.h"
 *   Everywhere else just #include "granflow.h".  Link with -lm.
 *
 * OPTIONS (define before the #include)
 *   GRANFLOW_IMPLEMENTATION  emit the definitions in this translation unit.
 *   GRANFLOW_STATIC          make every function static (private copy per TU).
 *   GRANFLOW_REAL            the floating type of the API, gf_real; default
 *                            double.  (Only double is implemented so far.)
 *
 * CONVENTIONS
 *   Names start with gf_ (functions, types) or GF_ (macros, status codes);
 *   gf__ / GF__ are private.  Functions that can fail return an int status
 *   (enum gf_status, GF_OK == 0) and write results through pointers, like
 *   GSL's gsl_sf_*_e.  Special functions return their value directly and
 *   follow C's j0()/y0() and GSL for special arguments (see each function).
 *
 *   The implementation assumes IEEE-754 binary64 double with round-to-nearest
 *   and no excess precision (FLT_EVAL_METHOD 0, e.g. x86-64 SSE2, AArch64,
 *   ARM VFP); it uses error-free transformations that need exactly that.
 *
 * LICENSE
 *   MIT (see LICENSE); (c) 2026 the granflow authors.
 */
#ifndef GRANFLOW_H
#define GRANFLOW_H

#define GRANFLOW_VERSION_MAJOR 0
#define GRANFLOW_VERSION_MINOR 1
#define GRANFLOW_VERSION_PATCH 0
#define GRANFLOW_VERSION_STRING "0.1.0"

/* ------------------------------------------------------------------------ */
/* Configuration                                                             */
/* ------------------------------------------------------------------------ */

#ifndef GRANFLOW_REAL
#define GRANFLOW_REAL double
#endif

#ifdef GRANFLOW_STATIC
#if defined(__GNUC__) || defined(__clang__)
#define GFDEF static __attribute__((unused))
#else
#define GFDEF static
#endif
#else
#define GFDEF extern
#endif

#ifdef __cplusplus
extern "C" {
#endif

/** The floating type of the whole API (GRANFLOW_REAL, default double). */
typedef GRANFLOW_REAL gf_real;

/* ------------------------------------------------------------------------ */
/* Status codes                                                              */
/* ------------------------------------------------------------------------ */

/** Status returned by every function that can fail.  Later versions only
 *  append codes; the values below never change. */
enum gf_status {
    GF_OK = 0,       /**< success: every output is finite and meaningful     */
    GF_EINVAL = 1,   /**< bad input: NaN, inf, out of range, NULL, no bracket */
    GF_ESTOPS = 2,   /**< the flow stops: angle <= alpha_min or h <= h_stop   */
    GF_EACCEL = 3,   /**< the flow accelerates: angle >= alpha_max            */
    GF_ESHALLOW = 4, /**< h <= h_min: no three-layer (basal/core/surface) flow */
    GF_ENOCONV = 5   /**< an iteration hit its bound before its tolerance     */
};

/** A static English description of a status code ("unknown status" for a
 *  value outside the enum).  Never NULL. */
GFDEF const char *gf_strerror(int status);

/* ------------------------------------------------------------------------ */
/* Special functions                                                         */
/* ------------------------------------------------------------------------ */
/* Accuracy (measured against mpmath at 50 digits, see README "Accuracy"):
 *   J0 J1 Y0 Y1: <= 3 ulp where |f(x)| >= env(x)/2, env = min(1, sqrt(2/(pi x))),
 *                and for |x| < 0.5; absolute error <= 4e-16 env(x) elsewhere
 *                (near zeros); verified for |x| <= 1e4 (tested to 4e6).
 *   I0 I1:       <= 3 ulp on |x| <= 700 (measured <= 2.4 ulp up to the
 *                overflow thresholds 713.9869 for I0, 713.9876 for I1);
 *                scaled forms <= 3 ulp on |x| <= 1e6.
 * Special values: NaN -> NaN.  J0(+-inf) = J1(+-inf) = 0, J0 even, J1 odd.
 *   Y0(0) = Y1(0) = -inf, Y(x < 0) = NaN, Y(+inf) = 0.  I0 even, I1 odd;
 *   I0(x), |I1(x)| overflow to +inf past |x| = 713.9869 (I0), 713.9876 (I1);
 *   the scaled forms
 *   e^-|x| I(x) never overflow and tend to 0 as |x| -> inf.               */

GFDEF gf_real gf_bessel_j0(gf_real x);        /**< J0(x), Bessel first kind  */
GFDEF gf_real gf_bessel_j1(gf_real x);        /**< J1(x)                     */
GFDEF gf_real gf_bessel_y0(gf_real x);        /**< Y0(x), second kind, x >= 0 */
GFDEF gf_real gf_bessel_y1(gf_real x);        /**< Y1(x), x >= 0             */
GFDEF gf_real gf_bessel_i0(gf_real x);        /**< I0(x), modified first kind */
GFDEF gf_real gf_bessel_i1(gf_real x);        /**< I1(x)                     */
GFDEF gf_real gf_bessel_i0_scaled(gf_real x); /**< e^-|x| I0(x)              */
GFDEF gf_real gf_bessel_i1_scaled(gf_real x); /**< e^-|x| I1(x)              */

/** s-th positive zero of J0 (s >= 1), within 1 ulp; NaN for s < 1. */
GFDEF gf_real gf_bessel_j0_zero(int s);
/** s-th positive zero of J1 (s >= 1, x = 0 not counted), within 1 ulp;
 *  NaN for s < 1. */
GFDEF gf_real gf_bessel_j1_zero(int s);

/** J0, Y0, J1 and Y1 at one x >= 1 for the price of about one of them
 *  (they share a modulus and a phase).  Any output pointer may be NULL.
 *  For x < 1 it evaluates the four functions separately.  Returns GF_EINVAL
 *  (outputs NaN) for NaN or x < 0, else GF_OK. */
GFDEF int gf_bessel_jy01(gf_real x, gf_real *j0, gf_real *y0, gf_real *j1, gf_real *y1);

/* ------------------------------------------------------------------------ */
/* Root finding                                                              */
/* ------------------------------------------------------------------------ */

/** A scalar function of one variable with a caller context. */
typedef gf_real (*gf_fn)(gf_real x, void *ctx);
/** A function and its derivative: writes f(x) to *f and f'(x) to *df. */
typedef void (*gf_fdf)(gf_real x, void *ctx, gf_real *f, gf_real *df);

/** Result of a root search. */
typedef struct {
    gf_real root;    /**< best estimate of the root (NaN on GF_EINVAL)      */
    gf_real f_root;  /**< f(root)                                            */
    gf_real lo, hi;  /**< final bracket: f changes sign on [lo, hi]          */
    int iterations;  /**< function evaluations after the two end points     */
} gf_root_result;

/** Brent's method (inverse quadratic interpolation, secant, bisection) on a
 *  bracket [a, b] with f(a) f(b) <= 0.  Stops when the bracket [lo, hi]
 *  holding the root is no wider than abs_tol + rel_tol |root| + 4 eps |root|
 *  + 2 DBL_TRUE_MIN (eps = DBL_EPSILON: the floor lets zero tolerances end
 *  at full precision instead of looping), or when f(root) == 0.  At most
 *  max_iter calls of f after the two end points.  Brent's method falls back
 *  to bisection whenever interpolation does not shrink the bracket fast
 *  enough, so it never needs more than about (log2((b - a)/tol))^2 calls;
 *  on smooth functions it needs a handful (see README).
 *  Returns GF_OK; GF_EINVAL for a NaN/inf end point or tolerance, a
 *  negative tolerance, a, b not bracketing a root, f returning NaN,
 *  max_iter < 1 or out == NULL; GF_ENOCONV when max_iter calls did not
 *  reach the tolerance (out holds the best bracket so far). */
GFDEF int gf_root_brent(gf_fn f, void *ctx, gf_real a, gf_real b, gf_real abs_tol,
                        gf_real rel_tol, int max_iter, gf_root_result *out);

/** Safeguarded Newton on a bracket [a, b] (f(a) f(b) <= 0) from x0 (the
 *  mid-point if x0 is outside): a Newton step is taken only when it lands
 *  strictly inside the current bracket and is at most half the step before
 *  last, otherwise the bracket is bisected; so it cannot diverge, and with
 *  no Newton step accepted it still ends after at most ~ log2((b-a)/tol)
 *  bisections.  With tol = abs_tol + rel_tol |x| + eps |x| + DBL_TRUE_MIN
 *  it stops when the last step is at most tol, the bracket at most 2 tol,
 *  or f(x) == 0; at most max_iter calls of fdf after the two end points.
 *  A non-finite derivative or Newton step only makes that step a
 *  bisection.  Statuses as gf_root_brent. */
GFDEF int gf_root_newton(gf_fdf fdf, void *ctx, gf_real x0, gf_real a, gf_real b,
                         gf_real abs_tol, gf_real rel_tol, int max_iter,
                         gf_root_result *out);

/* ------------------------------------------------------------------------ */
/* Quadrature                                                                */
/* ------------------------------------------------------------------------ */

/** Gauss-Legendre quadrature of order n (n = 4, 8, 16 or 32) of f over
 *  [a, b], composite over `panels` equal panels (panels >= 1).  Exact for
 *  polynomials of degree 2n - 1 on each panel; for f analytic in the Bernstein
 *  ellipse E_rho of each panel the error is <= 64 M rho^(-2n) / 15 (rho^2 - 1)
 *  times the panel length (M = max |f| on E_rho).  Returns GF_OK; GF_EINVAL
 *  for another n, panels < 1, NaN/inf a or b, result == NULL, or f returning
 *  NaN/inf (then *result is NaN).  a > b is allowed (the sign flips). */
GFDEF int gf_quad_gauss_legendre(gf_fn f, void *ctx, gf_real a, gf_real b, int n,
                                 int panels, gf_real *result);

/* ------------------------------------------------------------------------ */
/* The flow model: material and limiting angles (Louge 2003, Secs. II-V)     */
/* ------------------------------------------------------------------------ */
/* Units: lengths in grain diameters d, velocities in sqrt(g d), angles in
 * radians.  Every function validates its input: NaN, inf, negative depths,
 * angles outside (0, pi/2), mu_E <= 0, e_eff outside (0, 1), a1 <= 0 and
 * NULL pointers give GF_EINVAL, never a silent NaN. */

/** a1 of Jenkins' dense kinetic theory, 8 (1 + pi/12) / (5 sqrt(pi)) (Eq. 11). */
#define GF_A1_THEORY 1.1390305137971455

/** A granular material: internal friction mu_E (Eq. 8), effective
 *  restitution e_eff (Eq. 18) and the shear-stress constant a1 (Eq. 11). */
typedef struct {
    gf_real mu_e, e_eff, a1;
} gf_material;

/** Limiting angles [rad]: SFD flows exist for alpha_min < alpha < alpha_max
 *  (Eqs. 24, 26); basal flows (h = h_stop) up to alpha_max_basal (Eq. 47). */
typedef struct {
    gf_real alpha_min, alpha_max, alpha_max_basal;
} gf_limits;

/** The material whose limiting angles are alpha_min < alpha_max (radians,
 *  in (0, pi/2)) for the given a1 > 0: mu_E from Eq. (52) (independent of
 *  a1), e_eff from Eq. (53) with that a1.  GF_EINVAL if the angles are out
 *  of range or not ordered, or if e_eff would fall outside (0, 1). */
GFDEF int gf_material_from_limits(gf_real alpha_min, gf_real alpha_max, gf_real a1,
                                  gf_material *out);

/** Checks a material: GF_OK when mu_E > 0, 0 < e_eff < 1, a1 > 0, all
 *  finite, and 2 mu_E < sqrt(a1 a3) (the branch of Eq. 25 the model uses;
 *  true of every material from gf_material_from_limits); else GF_EINVAL. */
GFDEF int gf_material_check(const gf_material *m);

/** Limiting angles of a material (Eqs. 24, 26, 47).  GF_EINVAL for an
 *  invalid material (see gf_material_check); outputs NaN then. */
GFDEF int gf_flow_limits(const gf_material *m, gf_limits *out);

/** Height of basal flows h_stop(alpha) = j01 / m (Eqs. 45-46), in grain
 *  diameters.  GF_OK for alpha_min < alpha <= alpha_max_basal; GF_ESTOPS
 *  with *h_stop = +inf for alpha <= alpha_min (no flow at any depth);
 *  GF_EACCEL with *h_stop = NaN for alpha > alpha_max_basal (eta_b < 0: no
 *  basal flow); GF_EINVAL for bad input. */
GFDEF int gf_h_stop(const gf_material *m, gf_real alpha, gf_real *h_stop);

/** Bumpy base for the agitated boundary condition (Eqs. 54-56), lengths in
 *  grain diameters: bump diameter d_b, bump spacing delta (the paper takes
 *  delta = d_b) and restitution e_w of a grain on a bump. */
typedef struct {
    gf_real d_b, delta, e_w;
} gf_base;

/** h'_stop of Eq. (56): basal-flow height when the base dissipates like a
 *  collisional boundary (Eq. 55) instead of w = 0, with
 *  sin(theta) = (1 - d_b + delta) / (1 + d_b); h'_stop < h_stop.  Statuses
 *  as gf_h_stop; GF_EINVAL also for d_b <= 0, delta < 0, sin(theta) outside
 *  (0, 1], e_w outside [0, 1). */
GFDEF int gf_h_stop_agitated(const gf_material *m, gf_real alpha, const gf_base *base,
                             gf_real *h_stop);

/* ------------------------------------------------------------------------ */
/* The flow model: steady, fully developed flow of depth h (Secs. III-VI)     */
/* ------------------------------------------------------------------------ */

/** Layers, from the base up. */
enum gf_layer { GF_LAYER_BASAL = 0, GF_LAYER_CORE = 1, GF_LAYER_SURFACE = 2 };

/** A solved flow.  Fields that a non-OK status leaves undefined are NaN
 *  (see gf_flow_solve).  z is the height above the base, s = h - z the
 *  depth below the free surface. */
typedef struct {
    /* input */
    gf_material material;
    gf_real alpha, h;
    int status;            /**< the status gf_flow_solve returned            */
    /* core, Sec. III */
    gf_real eta_core;      /**< eta_core, rate-independent stress fraction (25) */
    gf_real xi_core;       /**< Xi_core, collisional friction S_I/N_I (10)    */
    gf_real nu_core;       /**< nu_core = 0.545 + 0.066 eta_core (29)         */
    /* surface layer, Sec. IV */
    gf_real k;             /**< k (31)                                        */
    gf_real ell;           /**< ell = lambda0 / k, surface-layer depth (33)   */
    /* basal flow and basal layer, Secs. V-VI */
    gf_real m;             /**< m (45)                                        */
    gf_real eta_b;         /**< eta_b (44)                                    */
    gf_real xi_b;          /**< Xi_b = S_I/N_I in the basal layer (10 with 44) */
    gf_real h_stop;        /**< j01 / m (46)                                  */
    gf_real h_min;         /**< depth where ell + b(h) = h: the three-layer
                                solution exists only for h > h_min            */
    gf_real b;             /**< basal-layer thickness, root of (51)           */
    /* velocities */
    gf_real u_b;           /**< u at z = b                                    */
    gf_real u_surface;     /**< u at z = h                                    */
    gf_real ubar;          /**< (1/h) int_0^h u dz                            */
    gf_real ubar_ratio;    /**< ubar / h^1.5 (Figs. 6, 10)                    */
    gf_real beta;          /**< (ubar / sqrt(h)) / (h / h_stop), Pouliquen's  */
    gf_real flow_rate;     /**< int_0^h u dz = h ubar (per unit width)        */
    /* Eq. (35) at the core's two interfaces */
    gf_real flux_error_surface; /**< (a2 / 2 a3) / ell^2                     */
    gf_real flux_error_basal;   /**< (a2 / 2 a3) / (h - b)^2                 */
    /* profile coefficients used by gf_flow_at */
    gf_real w_core;        /**< w = w_core sqrt(s) in the core (27)           */
    gf_real w_surf;        /**< w = w_surf I0(k s) in the surface layer (32)  */
    gf_real w1, w2;        /**< w = w1 J0(m s) + w2 Y0(m s), basal layer (48) */
    gf_real u_ell;         /**< u at z = h - ell                              */
} gf_flow;

/** The state at one height. */
typedef struct {
    gf_real z;             /**< height above the base                         */
    gf_real u;             /**< mean velocity                                 */
    gf_real w;             /**< fluctuation velocity sqrt(T)                  */
    gf_real nu;            /**< volume fraction from (21) with the layer's eta */
    gf_real nu_smooth;     /**< volume fraction from (21) with eta_core everywhere */
    gf_real eta;           /**< the layer's stress fraction                   */
    int layer;             /**< enum gf_layer                                 */
} gf_point;

/** Solves the flow of depth h (grain diameters) on an incline alpha (rad).
 *  Status, first match wins:
 *    GF_EINVAL   bad input (NaN, inf, h <= 0, alpha outside (0, pi/2), an
 *                invalid material, out == NULL): every output field NaN;
 *    GF_ESTOPS   alpha <= alpha_min: only the inputs are set;
 *    GF_EACCEL   alpha >= alpha_max: m, eta_b, xi_b and h_stop are set
 *                where alpha <= alpha_max_basal (basal flows remain
 *                possible), the rest NaN;
 *    GF_ESTOPS   h <= h_stop: core, surface and basal constants and h_stop,
 *                h_min are set, velocities NaN;
 *    GF_ESHALLOW h <= h_min: as above plus b (for h > h_stop);
 *    GF_OK       every field is finite.
 *  GF_ENOCONV is returned if an internal root search fails (not observed
 *  on the validation set). */
GFDEF int gf_flow_solve(const gf_material *m, gf_real alpha, gf_real h, gf_flow *out);

/** The profile at height z, 0 <= z <= h, of a flow solved with GF_OK.
 *  GF_EINVAL for NULL pointers, a flow whose status is not GF_OK, or z
 *  outside [0, h] (outputs NaN). */
GFDEF int gf_flow_at(const gf_flow *f, gf_real z, gf_point *out);

/** gf_flow_at for n heights z[0..n-1] into the caller's out[0..n-1]; stops
 *  at and returns the first non-OK status (n < 0 is GF_EINVAL). */
GFDEF int gf_flow_profile(const gf_flow *f, int n, const gf_real *z, gf_point *out);

/** Mass-weighted mean velocity int nu u dz / int nu dz (nu with the layer's
 *  eta), by Gauss-Legendre quadrature per layer (32 points each; the
 *  integrands are smooth inside each layer).  GF_EINVAL unless f solved
 *  with GF_OK. */
GFDEF int gf_flow_mass_average(const gf_flow *f, gf_real *u_mass);

/** The inverse of nu^2 g12(nu) = y for y >= 0 (Eqs. 12-13, 21): the volume
 *  fraction 0 <= nu < nu_c = 0.64 (nu_c for y = +inf).  GF_EINVAL for NaN
 *  or y < 0. */
GFDEF int gf_nu_from_pressure(gf_real y, gf_real *nu);

/** Pair distribution function at contact g12(nu) (Eqs. 12-13), 0 <= nu <
 *  0.64; NaN outside. */
GFDEF gf_real gf_g12(gf_real nu);

#ifdef __cplusplus
}
#endif

#endif /* GRANFLOW_H */

/* ======================================================================== */
/* Implementation                                                            */
/* ======================================================================== */
#ifdef GRANFLOW_IMPLEMENTATION
#ifndef GRANFLOW_IMPLEMENTATION_DONE
#define GRANFLOW_IMPLEMENTATION_DONE

#include <math.h>
#include <stdint.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

/* BEGIN GENERATED COEFFICIENTS (tools/gen_coeffs.py) */
/* Do not edit by hand: regenerate with  make regen  (needs python3-mpmath).
   Tables are double precision; piece k of an octave table covers
   [2^e (1 + s/4), 2^e (1 + (s+1)/4)) with index 4 (e - e0) + s, and holds
   coefficients of powers of v = x - (piece mid-point), lowest first. */
/* pi/4 = GF__PIO4_1 + GF__PIO4_2 + GF__PIO4_3; the first two have at most
   30 significant bits, so k * part is exact for integers |k| < 2^23. */
#define GF__PIO4_1 0.7853981629014015
#define GF__PIO4_2 4.960467895817611e-10
#define GF__PIO4_3 2.5850914908970526e-19
#define GF__PI_HI 3.141592653589793
#define GF__PI_LO 1.2246467991473532e-16
#define GF__TWO_OVER_PI 0.6366197723675814
#define GF__TWO_OVER_PI_LO -3.935735335036497e-17
#define GF__J01 2.404825557695773
#define GF__LAMBDA0 1.0656859208396776
/* J0(x) on [1,2): {c0_hi, c0_lo, c1, ...} */
static const double gf__J0_mid[4][11] = {
  {0.7077592621323531, 1.8317209432317273e-17, -0.4780817363768455, -0.1413988593431339, 0.058618982024316195, 0.008117378882794886, -0.00241891366933895, -0.0002156501023345658, 5.010165432716882e-05, 3.2771376789564315e-06, -6.236431398581003e-07},
  {0.5803466176708294, 5.279769680077023e-17, -0.5373311915843133, -0.09478014825930071, 0.06516416530846113, 0.004919782282658064, -0.0026740762022805066, -0.00012307783059109287, 5.5201290927176754e-05, 1.7973147192690423e-06, -6.855854896490514e-07},
  {0.44112483043421286, 1.5471675360525777e-17, -0.5722483524147061, -0.044485999089504576, 0.06838181934335409, 0.0014923962484561478, -0.0027850091482533082, -2.4240707886110876e-05, 5.7229434583568497e-05, 2.2146851407412191e-07, -7.08609075268755e-07},
  {0.29635394082757366, 2.5462412959838912e-17, -0.5816309249973307, 0.006924609585501274, 0.06813383157337029, -0.00198032009488108, -0.002746411260430119, 7.536977192876793e-05, 5.6082906591524145e-05, -1.3610372908855242e-06, -6.914942703453091e-07},
};
/* J1(x) on [1,2): {c0_hi, c0_lo, c1, ...} */
static const double gf__J1_mid[4][10] = {
  {0.4780817363768455, 2.6166201111906942e-17, 0.2827977186862675, -0.17585694607294855, -0.032469515530987786, 0.012094568346670038, 0.0012939005845544792, -0.00035071157617786716, -2.6215844780647453e-05, 5.612606052121889e-06},
  {0.5373311915843133, -2.87999701789734e-17, 0.18956029651860126, -0.19549249592538334, -0.019679129130530028, 0.01337038101137541, 0.0007384669678446442, -0.00038640903197669543, -1.437784780937475e-05, 6.170069422840627e-06},
  {0.5722483524147061, -4.9689262156543203e-17, 0.08897199817900915, -0.20514545803006223, -0.005969584993817521, 0.013925045741238568, 0.00014544424623070314, -0.00040060603743003034, -1.771701778307497e-06, 6.377275428007117e-06},
  {0.5816309249973307, 4.79737094126675e-17, -0.013849219171002411, -0.20440149472011082, 0.007921280379436076, 0.01373205630212338, -0.0004522186180183776, -0.00039258034161183616, 1.088772001658649e-05, 6.22324777160031e-06},
};
/* Y0(x) on [1,2): {c0_hi, c0_lo, c1, ...} */
static const double gf__Y0_mid[4][15] = {
  {0.1793687236615494, -6.097840417538864e-18, 0.6783822648935093, -0.39118759067233283, 0.09217801348482688, -0.07910358124239536, 0.06902865001709117, -0.051226747085204576, 0.039060513080249847, -0.03056144174684045, 0.024237238383563817, -0.01942537998352523, 0.01572366479575461, -0.013322291005147497, 0.010945758706370908},
  {0.3257032475988048, -2.722454438312811e-17, 0.49623048568142386, -0.3432990731381019, 0.04426377298686603, -0.025610194969691347, 0.02517089108350835, -0.015474473466069581, 0.009490584664751198, -0.006090034493978236, 0.00396148635443194, -0.0026013667318159576, 0.0017241515632283229, -0.0011809074459605384, 0.0007940886604373963},
  {0.42891756089319694, 2.224664955938184e-17, 0.3316944232719186, -0.31651860299180423, 0.0305798372571438, -0.004747191216651759, 0.0105471208281661, -0.005877818914114712, 0.002918821989268915, -0.0015826153954093326, 0.0008754027401300521, -0.0004871513294212407, 0.0002734268571289033, -0.00015743570168300566, 8.961951664838211e-05},
  {0.4925270421077948, 1.9301723410422813e-17, 0.1790480194971548, -0.294009659586472, 0.030915249749415823, 0.00417701531034268, 0.004512301902422341, -0.0026943057953853194, 0.001071205425459718, -0.0004947576515150736, 0.00023963174521412017, -0.00011586574627657594, 5.639757543198133e-05, -2.803810106859907e-05, 1.3840318745372195e-05},
};
/* Y1(x) on [1,2): {c0_hi, c0_lo, c1, ...} */
static const double gf__Y1_mid[4][15] = {
  {-0.6783822648935093, -2.071645244212308e-17, 0.7823751813446688, -0.27653404045446484, 0.3164143249631193, -0.34514325009893543, 0.30736048623709666, -0.2734235874189262, 0.24449062485811407, -0.21813571381830227, 0.19436053813534834, -0.17292473501692252, 0.15390247698401074, -0.14312306062386293, 0.12731137349654048},
  {-0.49623048568142386, -6.34716950698837e-18, 0.686598146276204, -0.13279131896059734, 0.10244077987838197, -0.12585445541819518, 0.09284684101740381, -0.0664340924524689, 0.048720222044948115, -0.03565340473346013, 0.026019995110847596, -0.018963943235311097, 0.013817326756039137, -0.010363280527538743, 0.0075449549767970065},
  {-0.3316944232719186, -2.7340233102981434e-17, 0.6330372059836085, -0.09173951177143135, 0.018988764866570425, -0.05273560414088327, 0.03526691350578662, -0.020431753908670455, 0.01266091801736414, -0.007878626884911925, 0.004872117266756268, -0.0030075562517119484, 0.0018554851617831193, -0.0011682931241374765, 0.0007200122981057913},
  {-0.1790480194971548, -7.406847993655436e-18, 0.588019319172944, -0.09274574924824747, -0.016708061241375617, -0.022561509512117824, 0.01616583477513598, -0.007498437976337677, 0.003958060523392483, -0.0021566859648374055, 0.0011587382921970713, -0.0006203571885629528, 0.0003319416526235908, -0.00018029982680953975, 9.63476413420542e-05},
};
/* F0(x) = (pi x/2)(J0^2 + Y0^2) - 1 on [2,32) */
static const double gf__F0_tab[16][13] = {
  {-0.019888258394607044, 0.014884130451165324, -0.008163985750276279, 0.003928146383723725, -0.0017612514924774418, 0.0007574349830260142, -0.00031755770038809214, 0.00013109538118429427, -5.363118240683222e-05, 2.1824380697163795e-05, -8.86652842868146e-06, 3.726575004719783e-06, -1.5151833695249263e-06},
  {-0.0140866913947715, 0.008974397710817029, -0.00419709995623182, 0.0017204187755161305, -0.0006556314412152461, 0.00023889866604894083, -8.456752585328857e-05, 2.9372590660665323e-05, -1.0075696710306978e-05, 3.4280740196311007e-06, -1.1609031328920562e-06, 4.013410581599282e-07, -1.3538063292455555e-07},
  {-0.010468352089046186, 0.005801279853664158, -0.002364914785960459, 0.000845221658530116, -0.0002805927113662352, 8.89196931371124e-05, -2.7318633342475732e-05, 8.216520364618419e-06, -2.43510041734646e-06, 7.142806232961909e-07, -2.0808925720304416e-07, 6.138350194665328e-08, -1.774788602398869e-08},
  {-0.00806841741190093, 0.003953418213603164, -0.0014279363797783547, 0.00045252617435714507, -0.00013318702487890148, 3.7389859291722254e-05, -1.0164023442244253e-05, 2.700984267798017e-06, -7.061649679288002e-07, 1.824532645398396e-07, -4.6745671853524546e-08, 1.20612020263324e-08, -3.0582540373605354e-09},
  {-0.005750434549734992, 0.0023978248974284803, -0.0007391124394798592, 0.00020018688304058272, -5.03770409729741e-05, 1.2088325779871762e-05, -2.8064163598475247e-06, 6.361543710146634e-07, -1.4167134018293076e-07, 3.1115665015132735e-08, -6.769567434740122e-09, 1.5182004213123049e-09, -3.258267875352227e-10},
  {-0.003932110295492105, 0.0013658008256402906, -0.00035175471800065483, 7.975510713775652e-05, -1.6818813921141948e-05, 3.383061939783655e-06, -6.582398430037451e-07, 1.2497259079635048e-07, -2.3289736851013956e-08, 4.2770698730269984e-09, -7.768832631376861e-10, 1.4357015659425641e-10, -2.5659696995186864e-11},
  {-0.002852297770014854, 0.0008479678357797211, -0.0001873475710138531, 3.6500223755702314e-05, -6.621147165213836e-06, 1.1463544296419414e-06, -1.9203005566894456e-07, 3.1386884676868255e-08, -5.034034695139484e-09, 7.953557754331094e-10, -1.241976529407628e-10, 1.9581097515727807e-11, -3.0043477855087094e-12},
  {-0.0021608170635381983, 0.000561053902055577, -0.0001084485788230909, 1.8509755635465636e-05, -2.944378198335518e-06, 4.4732784540251714e-07, -6.578075358886714e-08, 9.440150626810268e-09, -1.3293712627986733e-09, 1.8439539525929787e-10, -2.5270599193060013e-11, 3.4797922187430594e-12, -4.682222250979958e-13},
  {-0.001512900287989673, 0.0003298313593467317, -5.36301580271799e-05, 7.711562328464046e-06, -1.034700200111382e-06, 1.3271626521701097e-07, -1.648770740677506e-08, 1.99982998039152e-09, -2.380738604034171e-10, 2.7900928543671338e-11, -3.2325041943511196e-12, 3.868521208193471e-13, -4.396641977351155e-14},
  {-0.0010192225665829288, 0.00018289397658004884, -2.4516491976885633e-05, 2.9102695190397538e-06, -3.227414103853631e-07, 3.4247813911569373e-08, -3.5226815626387467e-09, 3.5397096184334165e-10, -3.4925150990115174e-11, 3.394613179635672e-12, -3.2610183477364486e-13, 3.1927402940077554e-14, -3.009257193127434e-15},
  {-0.0007324739839099431, 0.00011161624674422337, -1.2718403371823864e-05, 1.2845500242913818e-06, -1.2130202966807708e-07, 1.0968533492918843e-08, -9.619531169925547e-10, 8.245790919945046e-11, -6.943320184547701e-12, 5.762278389952207e-13, -4.7268066170499465e-14, 3.921160522726077e-15, -3.1571167310223707e-16},
  {-0.0005514810775584953, 7.299931002753744e-05, -7.230567087206969e-06, 6.352021679149933e-07, -5.220342576793682e-08, 4.110301464673668e-09, -3.1403105844996705e-10, 2.3459530727935947e-11, -1.7221607561508078e-12, 1.2464673713404002e-13, -8.918811755452563e-15, 6.422223038953958e-16, -4.512290922367951e-17},
  {-0.0003838243692917837, 4.2430732858733414e-05, -3.5122109310473817e-06, 2.5801001118446885e-07, -1.774156198252332e-08, 1.1694125837944788e-09, -7.483098100050815e-11, 4.68424662378672e-12, -2.882547030960605e-13, 1.7482404782601166e-14, -1.0493229488258505e-15, 6.531945339432046e-17, -3.8501824121071315e-18},
  {-0.00025737348851360736, 2.3317436129539872e-05, -1.5826136147305032e-06, 9.537633495077727e-08, -5.38283603419812e-09, 2.9133773418370115e-10, -1.5314502665519055e-11, 7.878112779194663e-13, -3.98547992747475e-14, 1.9887142784907106e-15, -9.819178584679237e-17, 4.95454103248955e-18, -2.404142085480643e-19},
  {-0.00018445314982604873, 1.4153731154609503e-05, -8.138913001827891e-07, 4.15683768253685e-08, -1.9887935529811622e-09, 9.127499443548308e-11, -4.069581727642282e-12, 1.7761109972310898e-13, -7.624904924941117e-15, 3.2300563301005803e-16, -1.3539639531852716e-17, 5.750971070967852e-19, -2.3703395830906854e-20},
  {-0.00013862996166739812, 9.224833775852224e-06, -4.6010391208814257e-07, 2.038627921616301e-08, -8.46313667811499e-10, 3.370848728995966e-11, -1.3045464573974751e-12, 4.942831809686621e-14, -1.842499325235032e-15, 6.778833426629231e-17, -2.4680333844925346e-18, 9.056614629781152e-20, -3.24329268278487e-21},
};
/* phi0(x) = theta0(x) - x + 1 pi/4 on [2,32) */
static const double gf__P0_tab[16][13] = {
  {-0.05159726834110489, 0.020291827503291254, -0.007747155765087807, 0.0029113235874375885, -0.0010877199941166597, 0.0004068755447894893, -0.0001530782744334917, 5.8082476421417085e-05, -2.2254551009153825e-05, 8.610043360586211e-06, -3.365339730383037e-06, 1.372034797957353e-06, -5.460836275558016e-07},
  {-0.043081506656013575, 0.014287961499069263, -0.004616340747374637, 0.00146731146866902, -0.0004623264626770766, 0.000145236891386343, -4.5679681856745465e-05, 1.442560179902978e-05, -4.58242997513871e-06, 1.46541902884287e-06, -4.721288477854471e-07, 1.5663999230264646e-07, -5.1204127786244024e-08},
  {-0.03693317039014942, 0.01057909780970261, -0.0029623368656446947, 0.000816650363926601, -0.00022293060141368457, 6.054093347622586e-05, -1.641491667236795e-05, 4.45562095295544e-06, -1.213082332859652e-06, 3.3166348578247864e-07, -9.114738309299174e-08, 2.558920525971784e-08, -7.111173722012958e-09},
  {-0.03229439150715877, 0.008134046292637656, -0.0020089971779947776, 0.0004890915590052305, -0.00011788747383531036, 2.8237437580559543e-05, -6.741834317192302e-06, 1.6083004851260079e-06, -3.840510539235195e-07, 9.191863325319894e-08, -2.207307935922596e-08, 5.3855129775099365e-09, -1.303875805163173e-09},
  {-0.027149199474808417, 0.005783693299509538, -0.0012128208374569405, 0.00025117888881107445, -5.1532427221507466e-05, 1.0501427534745933e-05, -2.1305083151436724e-06, 4.31145506468688e-07, -8.716744208595026e-08, 1.7620926853169548e-08, -3.568270885250855e-09, 7.493195342429034e-10, -1.5246265848124896e-10},
  {-0.022369950993883263, 0.003947632823158869, -0.0006883027351761459, 0.00011880832924117215, -2.0340226019086607e-05, 3.4599040581813097e-06, -5.856768455824486e-07, 9.879767937043473e-08, -1.662871038044082e-08, 2.7948264587839828e-09, -4.696704540560562e-10, 8.081941408045772e-11, -1.3600435740281628e-11},
  {-0.019009194013325712, 0.0028604566441221076, -0.00042641296224610965, 6.304871356232119e-05, -9.257604387411105e-06, 1.3514651161701892e-06, -1.9636870926301986e-07, 2.842766935452323e-08, -4.1040257958379595e-09, 5.912702388591511e-10, -8.508959892165714e-11, 1.2447000979693445e-11, -1.7900348850258248e-12},
  {-0.016520179285295332, 0.0021654963049048655, -0.00028174322667540196, 3.6411869419831885e-05, -4.6781673669236724e-06, 5.979980638509639e-07, -7.611187752384458e-08, 9.652822330867983e-09, -1.2206876605574684e-09, 1.5401054991546174e-10, -1.9399817705101756e-11, 2.4725994300119716e-12, -3.108777651364863e-13},
  {-0.013802837542470654, 0.0015151926233458815, -0.0001654158163308527, 1.7967361725087518e-05, -1.942631002321794e-06, 2.0917104015386086e-07, -2.244012116073355e-08, 2.399752103696817e-09, -2.5592849614334133e-10, 2.7216975164805542e-11, -2.8904746497661415e-12, 3.1809153700229666e-13, -3.368899157475041e-14},
  {-0.011315948308740217, 0.0010202624410867206, -9.163368333544221e-05, 8.200032234689816e-06, -7.313031206788402e-07, 6.501469638968722e-08, -5.763318536158002e-09, 5.095626390416653e-10, -4.494708692509704e-11, 3.95541842683656e-12, -3.4753265349379114e-13, 3.126558762554959e-14, -2.738875067196313e-15},
  {-0.009586291693707425, 0.0007330108953206879, -5.5889969283052245e-05, 4.249847088186751e-06, -3.223201740781036e-07, 2.438598023462554e-08, -1.8407678252720578e-09, 1.3865455059597038e-10, -1.042357463095927e-11, 7.821007715680307e-13, -5.85944417892446e-14, 4.4642939724648865e-15, -3.335197843365051e-16},
  {-0.008314310156420252, 0.0005517853767526478, -3.6539946078499136e-05, 2.414628818801766e-06, -1.5924028574400644e-07, 1.0481285526475757e-08, -6.886159330929467e-10, 4.516320248722719e-11, -2.9572169714859256e-12, 1.9332462795925386e-13, -1.2621438498567925e-14, 8.34418785496208e-16, -5.433831801559368e-17},
  {-0.0069333895228186875, 0.0003839717470054, -2.12316617598632e-05, 1.1722370234137075e-06, -6.462666441411116e-08, 3.557895604884971e-09, -1.9560592686778362e-10, 1.0739988867985785e-11, -5.889521354718508e-13, 3.223867752460666e-14, -1.7637874269564513e-15, 1.0027611129334803e-16, -5.474402706152631e-18},
  {-0.005675743992779643, 0.00025743974667929206, -1.166472167230454e-05, 5.279908992559037e-07, -2.3874830820097653e-08, 1.0785136740519391e-09, -4.867357208227029e-11, 2.194599256658232e-12, -9.886055054588507e-14, 4.448283371627565e-15, -2.0003852255413717e-16, 9.23009442867654e-18, -4.1440109229033927e-19},
  {-0.004804005594990698, 0.00018448717906733022, -7.079477000103542e-06, 2.714640239681776e-07, -1.0401692673428407e-08, 3.9827361094807235e-10, -1.5238793255417293e-11, 5.826633211063092e-13, -2.2263284847276986e-14, 8.499864496016969e-16, -3.243511047431197e-17, 1.2607257448817831e-18, -4.804834195714458e-20},
  {-0.00416426395179062, 0.0001386491825982669, -4.613695992255977e-06, 1.5343887998497524e-07, -5.100106442746495e-09, 1.6942730860026858e-10, -5.625372408018154e-12, 1.8667519838964744e-13, -6.19146291607588e-15, 2.0523018950883686e-16, -6.799923434640111e-18, 2.284437460606046e-19, -7.561565691413501e-21},
};
/* F1(x) = (pi x/2)(J1^2 + Y1^2) - 1 on [2,32) */
static const double gf__F1_tab[16][15] = {
  {0.06544133097514336, -0.05280839239327674, 0.03163438236951043, -0.01677839251081726, 0.008345393412003448, -0.003996831664255342, 0.0018695021495387753, -0.0008611728496479178, 0.00039267618329412256, -0.00017781931873742546, 8.013807101341559e-05, -3.596102786970881e-05, 1.6112930010294237e-05, -7.560055434678746e-06, 3.376714134401715e-06},
  {0.04526885095646654, -0.030558231293085415, 0.015309184062808338, -0.006778655409717377, 0.0028077936310180298, -0.0011168676724881365, 0.0004327863968538842, -0.0001647838423696968, 6.198638563332314e-05, -2.3119671936795104e-05, 8.570832373760812e-06, -3.162052022969435e-06, 1.1632803565829434e-06, -4.407639407058142e-07, 1.6145172038332698e-07},
  {0.03311596334447479, -0.01921183844859369, 0.008276249693220055, -0.0031492046630116955, 0.0011195446602112959, -0.0003815932419299389, 0.00012649200150255136, -4.1133037817091446e-05, 1.3195299485746405e-05, -4.19169912952116e-06, 1.322023349043844e-06, -4.1464659004109194e-07, 1.2955879204247472e-07, -4.129100717681408e-08, 1.283129636264063e-08},
  {0.025245202271861594, -0.012837050129273171, 0.004851149747584533, -0.0016192384288437672, 0.0005046471159896122, -0.00015065249958351988, 4.3690937235502413e-05, -1.2415895928159344e-05, 3.4768736711168906e-06, -9.631684103107473e-07, 2.646676970023501e-07, -7.227458413016558e-08, 1.964647730723013e-08, -5.4135138572324515e-09, 1.461986710226781e-09},
  {0.017793400008608264, -0.007629788132615925, 0.002434620913394521, -0.0006864646830864895, 0.00018068176132040193, -4.552288970007988e-05, 1.1131751005029499e-05, -2.664411106126701e-06, 6.277368456095736e-07, -1.461454263613848e-07, 3.3715278260486345e-08, -7.715698434305376e-09, 1.7577038320749527e-09, -4.1865784906500923e-10, 9.460357308239217e-11},
  {0.01205590333631693, -0.004272712395060119, 0.0011286115171024952, -0.0002636387333983741, 5.7502664799198024e-05, -1.200331221573894e-05, 2.430592132658675e-06, -4.814125600451618e-07, 9.377756924095518e-08, -1.8035250143884394e-08, 3.433936895491446e-09, -6.483684378676222e-10, 1.2169750870762594e-10, -2.3483718987411414e-11, 4.366063290655429e-12},
  {0.008695690887343092, -0.0026245814753732516, 0.0005911293364558918, -0.00011783563085072994, 2.1941996237961445e-05, -3.9108633445993064e-06, 6.761265262193442e-07, -1.1430412852977785e-07, 1.8997720988240896e-08, -3.1158387151631006e-09, 5.056708409804541e-10, -8.135308330490742e-11, 1.3001072422594326e-11, -2.1153518820818557e-12, 3.3451275605739837e-13},
  {0.0065630123902702215, -0.0017242311625633663, 0.0003383460671648731, -5.880262775419476e-05, 9.550744856530084e-06, -1.4852102372485762e-06, 2.2404631008276825e-07, -3.3048155879074595e-08, 4.79177690559595e-09, -6.854544765890483e-10, 9.699610392813538e-11, -1.3603248579271067e-11, 1.8942378320254176e-12, -2.6690784209941474e-13, 3.6751741541516645e-14},
  {0.004578646205081229, -0.001006669858576848, 0.00016548236453572032, -2.411218957171739e-05, 3.285412245362553e-06, -4.28782060537502e-07, 5.429932425157639e-08, -6.72452748627171e-09, 8.185907337161205e-10, -9.830240806843254e-11, 1.1675381019198308e-11, -1.3727138616275073e-12, 1.6035469686028074e-13, -1.9587069751793233e-14, 2.260373616317084e-15},
  {0.0030759673203287663, -0.0005551839662992947, 7.498776164045797e-05, -8.984414759756487e-06, 1.007221410405683e-06, -1.0820931994912947e-07, 1.1284267388042217e-08, -1.1510671935256075e-09, 1.1543322232890792e-10, -1.1420269697833123e-11, 1.1174504050049131e-12, -1.0829297722171049e-13, 1.0419552547097654e-14, -1.03074410190764e-15, 9.794859786718813e-17},
  {0.002206927479015319, -0.00033772405158462825, 3.869717657064143e-05, -3.935143007368618e-06, 3.745995677620565e-07, -3.418532966192787e-08, 3.0291049636503964e-09, -2.6261135397428257e-10, 2.238700515972395e-11, -1.8829977258719177e-12, 1.5665570627501962e-13, -1.2911583167538062e-14, 1.0562956658947018e-15, -8.799363201762722e-17, 7.109641705235367e-18},
  {0.0016598517537365833, -0.00022042149878054266, 2.192533367257648e-05, -1.9362118108152112e-06, 1.6011080755844105e-07, -1.269621827344223e-08, 9.777655449718909e-10, -7.369003270521336e-11, 5.4618529183812544e-12, -3.9948604395410827e-13, 2.890359337260767e-14, -2.0721365547275677e-15, 1.474453414280079e-16, -1.0618974631248138e-17, 7.463129405353081e-19},
  {0.0011541023432945314, -0.00012787110578019832, 1.061616125216968e-05, -7.827558042277139e-07, 5.4061050794981124e-08, -3.581418937162536e-09, 2.3048712342297146e-10, -1.4519567178684311e-11, 8.997197997076485e-13, -5.502670799303981e-14, 3.3295681786054167e-15, -1.9945047725062963e-16, 1.1871816085090901e-17, -7.402618324535262e-19, 4.3511631525066715e-20},
  {0.0007733059256781048, -7.016650041098148e-05, 4.771999997047851e-06, -2.883064315620299e-07, 1.6320029856291592e-08, -8.863526561319721e-10, 4.677484361223108e-11, -2.416714575704302e-12, 1.2284823412490768e-13, -6.164492609909741e-15, 3.0608782677169246e-16, -1.5057877499834624e-17, 7.356767790306023e-19, -3.700128976006998e-20, 1.785814709479664e-21},
  {0.0005539693123058351, -4.2554595082758894e-05, 2.4506064956735164e-06, -1.2538796896422512e-07, 6.012015881884681e-09, -2.766111388484518e-10, 1.2368087213311995e-11, -5.415049123524347e-13, 2.3328618032517234e-14, -9.922291473956234e-16, 4.176429221037859e-17, -1.742291570165612e-18, 7.217259204691006e-20, -3.047179941084961e-21, 1.2472655483277376e-22},
  {0.000416234726101101, -2.7720323368135527e-05, 1.3841146910259936e-06, -6.141116989381731e-08, 2.553581344002496e-09, -1.0190159208831422e-10, 3.952188698618772e-12, -1.5010729324901714e-13, 5.6103676273881755e-15, -2.0703970662684244e-16, 7.561733459746313e-18, -2.737752649813574e-19, 9.841989295897728e-21, -3.5837411576394234e-22, 1.2732569750120451e-23},
};
/* phi1(x) = theta1(x) - x + 3 pi/4 on [2,32) */
static const double gf__P1_tab[16][13] = {
  {0.1557402164278192, -0.061421806224889255, 0.023260222833332768, -0.00852062293333976, 0.0030330873689007436, -0.0010517598686203915, 0.0003555197216967569, -0.00011703388819555472, 3.7415911020145424e-05, -1.1555826252849177e-05, 3.416938314958764e-06, -9.613220925958827e-07, 2.418846290424909e-07},
  {0.12994075880020575, -0.04330833250703258, 0.013984347292405462, -0.004398069446694705, 0.0013522151689801646, -0.00040742146782689364, 0.00012045912715342498, -3.496323853638679e-05, 9.957628266060014e-06, -2.7786277860232847e-06, 7.578681902227208e-07, -2.0378190068109665e-07, 5.222354841172532e-08},
  {0.11130634536246913, -0.032054449373978784, 0.008999964285452466, -0.0024731484230219414, 0.0006670948983907802, -0.00017699913399529208, 4.6260995154552494e-05, -1.1919842695149242e-05, 3.0286852185274845e-06, -7.586402224514106e-07, 1.8720825432089164e-07, -4.5963320945903605e-08, 1.0946133294987077e-08},
  {0.09725677061847432, -0.02462357513687481, 0.006106322679264309, -0.0014874239341179606, 0.0003567047200561146, -8.436663149884833e-05, 1.970545395431853e-05, -4.549278148767724e-06, 1.0386405763547045e-06, -2.345413889616767e-07, 5.238169237909776e-08, -1.1675694772738352e-08, 2.5453011805623883e-09},
  {0.0816922205989953, -0.01748232991927214, 0.0036826735461263365, -0.0007650085729643331, 0.0001569624279738481, -3.185107972568489e-05, 6.3989974639350954e-06, -1.2738395358863816e-06, 2.5141361788353365e-07, -4.91984445579525e-08, 9.554415342398508e-09, -1.8965214388418874e-09, 3.6225039435063723e-10},
  {0.06725800237093052, -0.011912289920520942, 0.0020857615633413304, -0.00036142385920170825, 6.20413807899266e-05, -1.0559464107553497e-05, 1.7833213417649543e-06, -2.9903596559680177e-07, 4.981376236819348e-08, -8.24528040664973e-09, 1.3570160972977144e-09, -2.2692649475609381e-10, 3.692073339761707e-11},
  {0.057123059090011016, -0.008620727704005108, 0.0012897624608905383, -0.0001914231759280155, 2.8201704679484933e-05, -4.126783180080516e-06, 6.001216449002645e-07, -8.67695991034613e-08, 1.247893076136232e-08, -1.7855699322015666e-09, 2.543210765622521e-10, -3.665285178710291e-11, 5.1742751065488e-12},
  {0.04962526986045791, -0.006520220104934249, 0.0008509098659426485, -0.00011034435719008757, 1.422480247693137e-05, -1.8236889657972519e-06, 2.326122211435902e-07, -2.9528895877006398e-08, 3.731944390328501e-09, -4.696710541233383e-10, 5.888237723670501e-11, -7.448277865788728e-12, 9.270024593507554e-13},
  {0.0414474646385249, -0.004557777753267592, 0.0004987572077487512, -5.4325915852673864e-05, 5.891314689528896e-06, -6.362256264794334e-07, 6.8439769385582e-08, -7.335108096508838e-09, 7.834239538594245e-10, -8.335677747786705e-11, 8.846630484638698e-12, -9.712027556180053e-13, 1.0246979996456405e-13},
  {0.033969839040417796, -0.003066534759621516, 0.0002758921025928142, -2.4741053102340422e-05, 2.2117664709136003e-06, -1.9713316332445534e-07, 1.7520145935500265e-08, -1.552859022834571e-09, 1.3727728201300086e-10, -1.210281214686509e-11, 1.064785721831726e-12, -9.585407801242364e-14, 8.395531743480308e-15},
  {0.028772441905106267, -0.0022020676753519335, 0.0001681191534043256, -1.2804543636038328e-05, 9.729759316703525e-07, -7.376732875832747e-08, 5.5806443694259475e-09, -4.213066902231283e-10, 3.17425010351562e-11, -2.386666016263277e-12, 1.7914208687297216e-13, -1.367072560937891e-14, 1.0225117001164089e-15},
  {0.024951864176819473, -0.0016571012113847472, 0.00010984579129462812, -7.268128127343692e-06, 4.800482774097295e-07, -3.165122326625692e-08, 2.0833423810713108e-09, -1.3690448799680847e-10, 8.982231941225498e-12, -5.883707901809107e-13, 3.8486324904025025e-14, -2.549055147546649e-15, 1.662641469056091e-16},
  {0.020805394465570486, -0.0011527719265128468, 6.378823163201959e-05, -3.5251349322911722e-06, 1.9456215643892723e-07, -1.072503880192564e-08, 5.904845736453703e-10, -3.247142289427228e-11, 1.7835525266565651e-12, -9.779441422526338e-14, 5.359526355975931e-15, -3.052628997636037e-16, 1.6692893981922893e-17},
  {0.01703011776515204, -0.0007727083857046175, 3.502905290967321e-05, -1.586572061269581e-06, 7.179831914867772e-08, -3.24636082306988e-09, 1.466603764655299e-10, -6.620164207655077e-12, 2.9858624019090925e-13, -1.3452543387837362e-14, 6.057830006151952e-16, -2.7993220790804294e-17, 1.2586008206898194e-18},
  {0.014413773388569378, -0.0005536626002159439, 2.125374317600598e-05, -8.153619137349797e-07, 3.126025403480651e-08, -1.1977448576436559e-09, 4.586366791932997e-11, -1.7551300922889955e-12, 6.712571058469107e-14, -2.565371892393246e-15, 9.799856188830134e-17, -3.813587401881072e-18, 1.4551222323377084e-19},
  {0.012493938767601118, -0.00041606154683711206, 1.3848630722742323e-05, -4.6073190640885365e-07, 1.5320864916169115e-08, -5.092292531736429e-10, 1.691765527202854e-11, -5.61779282487828e-13, 1.864626367744725e-14, -6.185662045893154e-16, 2.0512577977548388e-17, -6.897652011124093e-19, 2.285322292001853e-20},
};
/* F0 = s A0(s), s = 1/x^2, x >= 32 */
static const double gf__A0_asy[6] = {
  -0.12499999999999992, 0.21093749999370665, -1.0986327370486504,
  11.775638377450116, -213.95194271838014, 5327.197704538131,
};
/* phi0 = B0(s)/x, s = 1/x^2, x >= 32 */
static const double gf__B0_asy[6] = {
  -0.125, 0.0651041666661767, -0.20957030662851497,
  1.638040065679699, -23.423513044810864, 487.4095162992711,
};
/* F1 = s A1(s), s = 1/x^2, x >= 32 */
static const double gf__A1_asy[6] = {
  0.3749999999999999, -0.35156249999271977, 1.5380858502223267,
  -15.140149365024255, 261.5406645984424, -6312.086917457389,
};
/* phi1 = B1(s)/x, s = 1/x^2, x >= 32 */
static const double gf__B1_asy[6] = {
  0.375, -0.16406249999941702, 0.3708984305143251,
  -2.3693671329445203, 30.562631643500037, -601.8666970970722,
};
/* J0 = P(x^2), x < 1 */
static const double gf__J0_small[9] = {
  1.0, -0.25, 0.015624999999999998,
  -0.0004340277777777681, 6.781684027727905e-06, -6.781684013364513e-08,
  4.70950034969059e-10, -2.402565245350336e-12, 9.256458290830365e-15,
};
/* J1 = x P(x^2), x < 1 */
static const double gf__J1_small[8] = {
  0.5, -0.0625, 0.0026041666666666245,
  -5.425347222188369e-05, 6.781684014473481e-07, -5.651400516539017e-09,
  3.363594587073431e-11, -1.4810340425735234e-13,
};
/* Y0 = (2/pi) ln(x) J0 + P(x^2), x < 1 */
static const double gf__S0_small[8] = {
  -0.07380429510868722, 0.17760601686906707, -0.016073968025937056,
  0.0005386026668506801, -9.495005162088257e-06, 1.0358466825520381e-07,
  -7.691990348879397e-10, 4.07634837802888e-12,
};
/* Y1 = (2/pi)(ln(x) J1 - 1/x) + x P(x^2), x < 1 */
static const double gf__S1_small[8] = {
  -0.19605709064623894, 0.05434868816051024, -0.0029553053360797557,
  7.164268749911717e-05, -9.926740594962023e-07, 8.931874399263736e-09,
  -5.647406738997055e-11, 2.611376786177299e-13,
};
/* I0 = P(x^2), x < 2 */
static const double gf__I0_small[11] = {
  1.0, 0.25, 0.015625,
  0.00043402777777777705, 6.781684027779244e-06, 6.781684027606858e-08,
  4.70950280948727e-10, 2.4028069702654183e-12, 9.386140410918654e-15,
  2.893684334707497e-17, 7.578695914107722e-20,
};
/* I1 = x P(x^2), x < 2 */
static const double gf__I1_small[10] = {
  0.5, 0.0625, 0.002604166666666664,
  5.4253472222231245e-05, 6.781684027631274e-07, 5.6514033701433906e-09,
  3.363929794095008e-11, 1.501781924052243e-13, 5.20866514952149e-16,
  1.5157445820083369e-18,
};
/* R0(x) = sqrt(x) e^-x I0(x) on [2,64): {c0_hi, c0_lo, c1, ...} */
static const double gf__R0_tab[20][14] = {
  {0.43114790834608724, 1.523984577539483e-17, -0.01851233803557126, 0.007866710669001159, -0.0019378488967325394, -0.00018258657654265668, 0.0004960105105952809, -0.00032470507131045917, 0.000153589998904224, -6.179142306050632e-05, 2.278578885106097e-05, -8.089900796266558e-06, 2.9376181131289942e-06, -1.0553901785158836e-06},
  {0.4236161973793802, -9.227670623095879e-18, -0.01208258039082784, 0.005080659772986839, -0.0016231005231681184, 0.0003104095293684199, 2.722149366855723e-05, -5.630819921391611e-05, 3.107165750017086e-05, -1.2561536798097194e-05, 4.332392212319012e-06, -1.3642832491493646e-06, 4.1698070677366405e-07, -1.2315814198610727e-07},
  {0.41866175699679437, 1.769183726276598e-17, -0.008063349480597849, 0.0031087724747186248, -0.001024383410023735, 0.0002617367112552724, -4.0776123959058307e-05, -3.3527701428724437e-06, 5.547536906901933e-06, -2.6443282157581354e-06, 9.34105768460798e-07, -2.82661527619571e-07, 7.904246225233781e-08, -2.066036474060374e-08},
  {0.41529429394536477, -1.0023814760862936e-17, -0.005604897845711605, 0.0019133930106416963, -0.0006027207094650287, 0.00016284363191273636, -3.463100852562443e-05, 4.540465070826001e-06, 3.522484362870973e-07, -4.82524204257662e-07, 2.023289616794582e-07, -6.349963295121269e-08, 1.7337660693867216e-08, -4.2610503562929465e-09},
  {0.41195675701733075, 4.348579649799052e-18, -0.0035253563647373487, 0.0009824134201858578, -0.0002709561723523421, 7.006669817438308e-05, -1.6105068949034893e-05, 3.0992699734215725e-06, -4.4076632363086484e-07, 2.1292148873108192e-08, 1.3236087907131827e-08, -6.3166076372129005e-09, 1.987003995674842e-09, -4.885664087330394e-10},
  {0.40919950777955794, 1.9892304134357155e-18, -0.0021579035107451004, 0.0004669964538047747, -0.0001034002191730419, 2.288918809487436e-05, -4.88905179802756e-06, 9.700162724777668e-07, -1.7200746709719482e-07, 2.586665601320371e-08, -2.9111346500038512e-09, 1.0655545546186177e-10, 6.596139612994444e-11, -2.482452704364914e-11},
  {0.4074240217538278, -5.3329614004854545e-18, -0.001462201464963171, 0.0002568049508985916, -4.613087562105507e-05, 8.451912449823673e-06, -1.557323412107105e-06, 2.817543668918793e-07, -4.86678555725105e-08, 7.800579901703702e-09, -1.1240840378104119e-09, 1.3860085258569373e-10, -1.2703309779304587e-11, 3.155636668361397e-13},
  {0.4061796288424635, 1.8160459170750793e-17, -0.0010595597672037205, 0.00015693836977602381, -2.360770765918433e-05, 3.617779318740458e-06, -5.641889667449912e-07, 8.877506071827557e-08, -1.386709413402004e-08, 2.1058847636637553e-09, -3.040801066052515e-10, 4.0805722532872644e-11, -4.980658894900438e-12, 5.172956619747919e-13},
  {0.40487857374516906, -1.828276286366313e-17, -0.0007103678405415613, 8.555522673731183e-05, -1.0388986432424663e-05, 1.2750185558950099e-06, -1.585773023623921e-07, 2.001963724483283e-08, -2.5616706040024065e-09, 3.301290782265187e-10, -4.2333254345790275e-11, 5.332121038145207e-12, -6.75458005565236e-13, 7.752279465499013e-14},
  {0.4037332934754428, 2.1912035414373037e-17, -0.0004617422763201769, 4.46624276885225e-05, -4.338383047388487e-06, 4.235765209222121e-07, -4.161757329653411e-08, 4.1214916294495634e-09, -4.1215793336005954e-10, 4.168446538353034e-11, -4.2629210024683065e-12, 4.403161320332376e-13, -4.7284413570327946e-14, 4.878117775684221e-15},
  {0.4029594169116741, 1.036304729252758e-17, -0.00032428674508168083, 2.6239839081922017e-05, -2.128816983357641e-06, 1.7322803660473676e-07, -1.4145045444321388e-08, 1.1597588392953397e-09, -9.555913616297974e-11, 7.921201715961693e-12, -6.612950528953627e-13, 5.569824195556181e-14, -4.8529931997994465e-15, 4.1657415317098445e-16},
  {0.4024011549800442, -2.699263993590822e-17, -0.00024027480813747714, 1.671861092634151e-05, -1.1654142955594902e-06, 8.140122323528551e-08, -5.69837185186315e-09, 3.9990918466432407e-10, -2.8145963291327467e-11, 1.9875257733299612e-12, -1.408842010963674e-13, 1.0034433010951279e-14, -7.311862184293607e-16, 5.2736591553124325e-17},
  {0.40180478139600334, -6.575581588158836e-18, -0.00016447834696911982, 9.461070195973449e-06, -5.448474586508311e-07, 3.1416072124173996e-08, -1.8139097079495296e-09, 1.0488597684297647e-10, -6.0746230602496244e-12, 3.524404498019277e-13, -2.0471843599848967e-14, 1.1926782868447072e-15, -7.29234279350226e-17, 4.2727364736376486e-18},
  {0.4012699087930323, 5.945242833164184e-18, -0.00010871490529336993, 5.081147857153076e-06, -2.376559472249795e-07, 1.1124181448784357e-08, -5.211229383326568e-10, 2.443359571079921e-11, -1.146661255665357e-12, 5.3865350451690615e-14, -2.5322007924612005e-15, 1.1921283241702147e-16, -5.787157709899667e-18, 2.7317514542413382e-19},
  {0.4009035359819592, -1.462470250116074e-17, -7.716938677702842e-05, 3.0378157744472196e-06, -1.1964450767825408e-07, 4.714647006253104e-09, -1.8588382160672797e-10, 7.33300175630995e-12, -2.894561635532936e-13, 1.1432941015788673e-14, -4.5180577932825655e-16, 1.7869904503654333e-17, -7.220646976031999e-19, 2.860424790477261e-20},
  {0.4006368487838702, 1.1265070734886011e-17, -5.760275202296263e-05, 1.9587452474251016e-06, -6.662988697410984e-08, 2.267371928518199e-09, -7.718725326820294e-11, 2.6287212448083253e-12, -8.956270143511845e-14, 3.052820718212748e-15, -1.040966088068208e-16, 3.551567252451887e-18, -1.2310129964070532e-19, 4.2043875724540164e-21},
  {0.4003497951814709, -1.6556477904425755e-17, -3.973605065264884e-05, 1.1220657778933323e-06, -3.169253574832017e-08, 8.953731151055388e-10, -2.5302474374385457e-11, 7.152164927701941e-13, -2.022245252192368e-14, 5.719411514194895e-16, -1.616940046765506e-17, 4.575844656097635e-19, -1.3517335928083668e-20, 3.8279046921727877e-22},
  {0.40009048364959304, 2.2695272007472896e-17, -2.64412822958711e-05, 6.089938370905886e-07, -1.4028511114914205e-08, 3.2320664519871573e-10, -7.447676195546088e-12, 1.7164650276296023e-13, -3.956629692314614e-15, 9.122057402061792e-17, -2.102850206613965e-18, 4.849949967354782e-20, -1.1506547555567968e-21, 2.6549105943804126e-23},
  {0.3999118641986096, -2.5925233521050876e-17, -1.8853702672944364e-05, 3.6665273772757827e-07, -7.131175978072286e-09, 1.3871273020849642e-10, -2.698494041398617e-12, 5.25022182964725e-14, -1.0216125833353047e-15, 1.988144123037978e-17, -3.868991383789438e-19, 7.531292571242987e-21, -1.4957078743238118e-22, 2.9123005101545523e-24},
  {0.39978134084271216, 4.0646372763748586e-18, -1.4118894697745537e-05, 2.3759814070692018e-07, -3.9987189266648665e-09, 6.730306672971489e-11, -1.1328844474878568e-12, 1.907101600210912e-14, -3.2107041499425293e-16, 5.405868761565647e-18, -9.101928026627515e-20, 1.5327753141818235e-21, -2.620112521313101e-23, 4.413156496121528e-25},
};
/* R0 = Q0(1/x), x >= 64: {c0_hi, c0_lo, c1, ...} */
static const double gf__Q0_asy[9] = {
  0.3989422804014327, -2.5264783036013357e-17, 0.049867785050181884,
  0.028050629086977287, 0.029219407212433022, 0.044741738251449725,
  0.09066709903568408, 0.22366155974256974, 0.8666157103135604,
};
/* R1(x) = sqrt(x) e^-x I1(x) on [2,64): {c0_hi, c0_lo, c1, ...} */
static const double gf__R1_tab[20][14] = {
  {0.31682492401138557, -1.3802455773908279e-18, 0.043917445665504914, -0.020448932775772637, 0.00776336977615556, -0.0022982103095402244, 0.0004800783225947615, -3.621923006641552e-05, -2.5253125068546638e-05, 1.685049565860633e-05, -6.977991948859659e-06, 2.428308743513616e-06, -8.002918831852118e-07, 2.532648407070557e-07},
  {0.33451249019230145, -1.56712513656948e-17, 0.02828325442484216, -0.01169585821695944, 0.004243543660493789, -0.001291741484260327, 0.0003165169297822615, -5.6621487755920674e-05, 4.135359026643754e-06, 1.9714922911995535e-06, -1.2033624719371178e-06, 4.408954493957953e-07, -1.3621092285528674e-07, 3.790610270769368e-08},
  {0.34618890643976663, -4.642384406462322e-19, 0.019213018797063657, -0.006922288390918095, 0.002321056462866832, -0.0006896397185610415, 0.0001753792158676252, -3.6703287775723855e-05, 5.749678640906627e-06, -4.011172263040782e-07, -1.3956445232189138e-07, 7.915368533262866e-08, -2.6466658067847688e-08, 7.178743923249924e-09},
  {0.3543168235736045, 1.7783934833277317e-17, 0.01373522722861297, -0.004286778599983517, 0.0013002191080425263, -0.000365774638878493, 9.201944389258155e-05, -2.0107905205750176e-05, 3.675516736772336e-06, -5.126754855666576e-07, 3.400690880618017e-08, 9.023475986684224e-09, -4.882379718947597e-09, 1.4624731908642796e-09},
  {0.36265842765066786, -4.386920389777938e-18, 0.009002948516588727, -0.002287051708243004, 0.0005853272197904049, -0.00014624752252963264, 3.445530909275862e-05, -7.4337658812294e-06, 1.4335784035191234e-06, -2.403715732050723e-07, 3.3250835437497204e-08, -3.202930643566072e-09, -3.6309827838088494e-11, 1.096271400315549e-10},
  {0.36984164901612576, -4.884434710540731e-18, 0.005735890671057112, -0.0011510768402786939, 0.00023535157796082578, -4.8581459682640735e-05, 9.925575789564966e-06, -1.9575900220765562e-06, 3.639361610468205e-07, -6.249103835870917e-08, 9.721157859299202e-09, -1.3357496686506615e-09, 1.5415755863237553e-10, -1.2546446416189986e-11},
  {0.3746215109231856, -8.893362109555754e-18, 0.003985471528858727, -0.0006604285324990919, 0.00011104697330828898, -1.8964882354685566e-05, 3.273024241543898e-06, -5.636435456893272e-07, 9.513016935611249e-08, -1.5437795638284652e-08, 2.366925339560432e-09, -3.375398499125463e-10, 4.444175027172282e-11, -5.158665135628034e-12},
  {0.3780414271524289, 1.0597028039579409e-17, 0.0029354398798726953, -0.00041516369885650264, 5.9274449547069765e-05, -8.565822794299927e-06, 1.2544282986920678e-06, -1.856751783279662e-07, 2.7555209018568505e-08, -4.048017362859753e-09, 5.798170540188301e-10, -7.978679306936359e-11, 1.0520312139621236e-11, -1.2804954283755745e-12},
  {0.38167495180767363, -1.9113077321714805e-17, 0.0019994579481801707, -0.00023244428240395002, 2.715853702215819e-05, -3.193974486345451e-06, 3.7880663549441076e-07, -4.538701939957234e-08, 5.496731410243381e-09, -6.714432741354729e-10, 8.21938445932024e-11, -1.0010053399979427e-11, 1.251061954518158e-12, -1.4504948835556964e-13},
  {0.38492003785932977, 1.105894275746868e-17, 0.001316890258870768, -0.00012395625724061633, 1.169889824647792e-05, -1.1076716628354607e-06, 1.0529038499850555e-07, -1.0058128565453428e-08, 9.668294677576711e-10, -9.364121692394967e-11, 9.143254932360627e-12, -9.005564337214087e-13, 9.218522106284267e-14, -9.147115739820177e-15},
  {0.38713669105460496, -1.5961191478160883e-17, 0.0009328531241997248, -7.382200499571997e-05, 5.851772210704779e-06, -4.6475034966380307e-07, 3.699240611741234e-08, -2.9521374181907465e-09, 2.3633086557473783e-10, -1.899184678719483e-11, 1.5331328751994765e-12, -1.2449651781581262e-13, 1.04080264969004e-14, -8.57133612708041e-16},
  {0.38874750833923855, 6.941305742634158e-18, 0.0006953963628309977, -4.7483848932266775e-05, 3.2461188720299862e-06, -2.2219922845538757e-07, 1.5231601805068327e-08, -1.0458107023882437e-09, 7.193901262078535e-11, -4.95914103634521e-12, 3.42690383705425e-13, -2.375473184811319e-14, 1.67945681020534e-15, -1.1737849178237254e-16},
  {0.39047905912136743, 1.8697347786517773e-17, 0.0004790817434867789, -2.7138388022240376e-05, 1.5384468061190326e-06, -8.728336621839701e-08, 4.9563418198863984e-09, -2.8171270214274493e-10, 1.6029117187661925e-11, -9.1308852878212e-13, 5.204239967959707e-14, -2.972643256093383e-15, 1.7768368343948486e-16, -1.0187132301503932e-17},
  {0.39204142323335184, 1.4758047107402156e-17, 0.0003184532134679258, -1.4702110756134979e-05, 6.790734488116782e-07, -3.1381195116718494e-08, 1.4509478708193512e-09, -6.712420228173611e-11, 3.1072001879252036e-12, -1.43926163064409e-13, 6.669258146687305e-15, -3.093687821730738e-16, 1.4777717561943637e-17, -6.867064548532633e-19},
  {0.3931166832109137, 2.6792559471461688e-17, 0.00022691655545097983, -8.84147230883098e-06, 3.4460549627337214e-07, -1.3435877465494943e-08, 5.240390833827369e-10, -2.044670535503134e-11, 7.980942157538959e-13, -3.1164871489318634e-14, 1.217307383479355e-15, -4.757788766001978e-17, 1.8982799345669957e-18, -7.427116989233641e-20},
  {0.39390196521878273, -8.442955064534474e-18, 0.00016985081144108705, -5.724992599927589e-06, 1.9301170507059024e-07, -6.5087573477831114e-09, 2.1954462866039498e-10, -7.407348011075264e-12, 2.499903342130547e-13, -8.439362157695772e-15, 2.8496446265228327e-16, -9.626039648000667e-18, 3.3018112433143976e-19, -1.11612471421977e-20},
  {0.39474964530885337, -6.883448370940416e-18, 0.0001175159099945579, -3.294369106581006e-06, 9.236683296866402e-08, -2.590182670795901e-09, 7.26470074958393e-11, -2.0378896714136867e-12, 5.717736644816802e-14, -1.6045255257086804e-15, 4.500497689948825e-17, -1.263439673736428e-18, 3.699417532881416e-20, -1.0390139092555457e-21},
  {0.39551755959855184, -1.9153003789271273e-17, 7.840632833043067e-05, -1.7952307842236619e-06, 4.110870963716017e-08, -9.414407698735453e-10, 2.15624952648155e-11, -4.939161280605473e-13, 1.1315078932777087e-14, -2.5924613842005294e-16, 5.938698837557467e-18, -1.3609821541791403e-19, 3.2070303668635477e-21, -7.351578395488817e-23},
  {0.39604770410941154, -1.893484035305921e-17, 5.60090881460024e-05, -1.0838333231365343e-06, 2.097479265276103e-08, -4.0594270299447e-10, 7.857138681840924e-12, -1.5208888356566923e-13, 2.944183769215251e-15, -5.699898077851792e-17, 1.1034185665616876e-18, -2.1365591553913353e-20, 4.2197019968008866e-22, -8.172108041730706e-24},
  {0.39643571077432516, -2.9242443959831172e-18, 4.199914526763732e-05, -7.037587286451136e-07, 1.1793161207512814e-08, -1.976333455198509e-10, 3.3121821844753153e-12, -5.551274378248893e-14, 9.304568514262592e-16, -1.5596428522741628e-17, 2.6142303836910994e-19, -4.382533950122973e-21, 7.456404076462416e-23, -1.2501624141255092e-24},
};
/* R1 = Q1(1/x), x >= 64: {c0_hi, c0_lo, c1, ...} */
static const double gf__Q1_asy[9] = {
  0.3989422804014327, -2.4537642400270762e-17, -0.1496033551505404,
  -0.04675104848031002, -0.040907169580498885, -0.057525166443527044,
  -0.11080940790900538, -0.264572495192557, -0.9958508648650005,
};
/* sin z = z + z^3 KS(z^2), |z| <= pi/4 + 1/32 */
static const double gf__sin_k[7] = {
  -0.16666666666666666, 0.00833333333333333, -0.00019841269841262789,
  2.755731921763995e-06, -2.5052105665790117e-08, 1.605844534799668e-10,
  -7.58180991976727e-13,
};
/* cos z = 1 - z^2/2 + z^4 KC(z^2), |z| <= pi/4 + 1/32 */
static const double gf__cos_k[6] = {
  0.041666666666666664, -0.0013888888888886686, 2.4801587297733837e-05,
  -2.755731675788423e-07, 2.08760434024533e-09, -1.137551029129312e-11,
};
/* Gauss-Legendre order 4: nodes x > 0 */
static const double gf__gl4_x[2] = {
  0.8611363115940526, 0.33998104358485626,
};
/* Gauss-Legendre order 4: weights */
static const double gf__gl4_w[2] = {
  0.34785484513745385, 0.6521451548625461,
};
/* Gauss-Legendre order 8: nodes x > 0 */
static const double gf__gl8_x[4] = {
  0.9602898564975363, 0.7966664774136267, 0.525532409916329,
  0.1834346424956498,
};
/* Gauss-Legendre order 8: weights */
static const double gf__gl8_w[4] = {
  0.10122853629037626, 0.22238103445337448, 0.31370664587788727,
  0.362683783378362,
};
/* Gauss-Legendre order 16: nodes x > 0 */
static const double gf__gl16_x[8] = {
  0.9894009349916499, 0.9445750230732326, 0.8656312023878318,
  0.755404408355003, 0.6178762444026438, 0.45801677765722737,
  0.2816035507792589, 0.09501250983763744,
};
/* Gauss-Legendre order 16: weights */
static const double gf__gl16_w[8] = {
  0.027152459411754096, 0.062253523938647894, 0.09515851168249279,
  0.12462897125553388, 0.14959598881657674, 0.16915651939500254,
  0.18260341504492358, 0.1894506104550685,
};
/* Gauss-Legendre order 32: nodes x > 0 */
static const double gf__gl32_x[16] = {
  0.9972638618494816, 0.9856115115452684, 0.9647622555875064,
  0.9349060759377397, 0.8963211557660521, 0.84936761373257,
  0.7944837959679424, 0.7321821187402897, 0.6630442669302152,
  0.5877157572407623, 0.5068999089322294, 0.42135127613063533,
  0.33186860228212767, 0.23928736225213706, 0.1444719615827965,
  0.04830766568773832,
};
/* Gauss-Legendre order 32: weights */
static const double gf__gl32_w[16] = {
  0.007018610009470096, 0.01627439473090567, 0.02539206530926206,
  0.03427386291302143, 0.04283589802222668, 0.050998059262376175,
  0.058684093478535544, 0.06582222277636185, 0.0723457941088485,
  0.07819389578707031, 0.08331192422694675, 0.08765209300440381,
  0.09117387869576389, 0.09384439908080457, 0.09563872007927486,
  0.0965400885147278,
};
/* END GENERATED COEFFICIENTS */

/* ------------------------------------------------------------------------ */
/* Status codes                                                              */
/* ------------------------------------------------------------------------ */

GFDEF const char *gf_strerror(int status)
{
    switch (status) {
    case GF_OK: return "success";
    case GF_EINVAL: return "invalid argument (NaN, inf, out of range, NULL or no bracket)";
    case GF_ESTOPS: return "no steady flow: the flow stops (angle <= alpha_min or h <= h_stop)";
    case GF_EACCEL: return "no steady flow: the flow accelerates (angle >= alpha_max)";
    case GF_ESHALLOW: return "flow too shallow for the three-layer model (h <= h_min)";
    case GF_ENOCONV: return "iteration bound reached before the tolerance";
    default: return "unknown status";
    }
}

/* ------------------------------------------------------------------------ */
/* Private arithmetic helpers                                                */
/* ------------------------------------------------------------------------ */

#define GF__NAN (0.0 * HUGE_VAL)   /* computed, so no FP_NAN/NAN macro is needed */
#define GF__LEN(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* Polynomials c[0] + c[1] v + ... + c[n-1] v^(n-1) by Estrin's scheme
 * (n <= 8 resp. n <= 16; n is a compile-time constant at every call, so the
 * tests on it fold away).  Estrin halves the dependency chain of Horner's
 * rule (4 multiply-add levels for 16 terms instead of 15), which is what
 * limits the speed here; its rounding error is of the same order as
 * Horner's for these well-conditioned polynomials (terms decrease fast). */
#define GF__C(i) ((i) < n ? c[i] : 0.0)
static inline double gf__poly8(const double *c, int n, double v)
{
    double v2 = v * v, v4 = v2 * v2;
    double a0 = GF__C(0) + GF__C(1) * v, a1 = GF__C(2) + GF__C(3) * v;
    double a2 = GF__C(4) + GF__C(5) * v, a3 = GF__C(6) + GF__C(7) * v;
    return (a0 + a1 * v2) + (a2 + a3 * v2) * v4;
}

static inline double gf__poly16(const double *c, int n, double v)
{
    double v2 = v * v, v4 = v2 * v2, v8 = v4 * v4;
    double a0 = GF__C(0) + GF__C(1) * v, a1 = GF__C(2) + GF__C(3) * v;
    double a2 = GF__C(4) + GF__C(5) * v, a3 = GF__C(6) + GF__C(7) * v;
    double a4 = GF__C(8) + GF__C(9) * v, a5 = GF__C(10) + GF__C(11) * v;
    double a6 = GF__C(12) + GF__C(13) * v, a7 = GF__C(14) + GF__C(15) * v;
    double b0 = a0 + a1 * v2, b1 = a2 + a3 * v2, b2 = a4 + a5 * v2, b3 = a6 + a7 * v2;
    return (b0 + b1 * v4) + (b2 + b3 * v4) * v8;
}
#undef GF__C

static inline double gf__poly(const double *c, int n, double v)
{
    return n <= 8 ? gf__poly8(c, n, v) : gf__poly16(c, n, v);
}

/* For polynomials whose constant term does not dominate (the direct
 * approximations): the two lowest orders by Horner, so that the rounding of
 * the result is the last operation, and the tail by Estrin.  Error about
 * 0.5 ulp + 2 ulp * |v^2 tail| / |result|. */
static inline double gf__poly_acc(const double *c, int n, double v)
{
    return c[0] + v * (c[1] + v * gf__poly(c + 2, n - 2, v));
}

/* Tables with the constant term split as {c0_hi, c0_lo, c1, c2, ...}:
 * c0_hi + (c0_lo + v (c1 + c2 v + ...)), one final rounding. */
static inline double gf__poly_split(const double *c, int n, double v)
{
    return c[0] + (c[1] + v * gf__poly(c + 2, n - 2, v));
}

static inline uint64_t gf__bits(double x)
{
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

static inline double gf__from_bits(uint64_t b)
{
    double x;
    memcpy(&x, &b, sizeof x);
    return x;
}

/* Index and mid-point of the quarter-octave piece holding x:
   x in [2^e (1 + s/4), 2^e (1 + (s+1)/4)), index 4 (e - e0) + s, and the
   mid-point 2^e (1 + (2s+1)/8) is x with its mantissa cut after 2 bits and
   the third bit set.  v = x - mid is exact (Sterbenz). */
static inline int gf__piece(double x, int e0, double *v)
{
    uint64_t b = gf__bits(x);
    int e = (int)(b >> 52) - 1023;
    int s = (int)((b >> 50) & 3u);
    double mid = gf__from_bits((b & ~(((uint64_t)1 << 50) - 1u)) | ((uint64_t)1 << 49));
    *v = x - mid;
    return 4 * (e - e0) + s;
}

/* Error-free transformations (need round-to-nearest binary64, no excess
 * precision).  two_sum: a + b = s + e exactly (Knuth).  fast_two_sum: the
 * same when |a| >= |b| (Dekker).  two_prod: a b = p + e exactly; with a
 * hardware FMA it is fma(a, b, -p), otherwise Dekker's product with
 * Veltkamp's 27-bit split (valid for |a|, |b| < 2^995).  Both give the same
 * exact e, so results do not depend on which one is compiled. */
static inline void gf__two_sum(double a, double b, double *s, double *e)
{
    double t = a + b, bb = t - a;
    *s = t;
    *e = (a - (t - bb)) + (b - bb);
}

static inline void gf__fast_two_sum(double a, double b, double *s, double *e)
{
    double t = a + b;
    *s = t;
    *e = b - (t - a);
}

static inline void gf__two_prod(double a, double b, double *p, double *e)
{
#if defined(FP_FAST_FMA) || defined(__FMA__)
    *p = a * b;
    *e = fma(a, b, -*p);
#else
    const double split = 134217729.0; /* 2^27 + 1 */
    double t = split * a, ah = t - (t - a), al = a - ah;
    double u = split * b, bh = u - (u - b), bl = b - bh;
    *p = a * b;
    *e = ((ah * bh - *p) + ah * bl + al * bh) + al * bl;
#endif
}

/* (ah + al)(bh + bl) rounded once: error 0.5 ulp + |al bl| + 2^-104. */
static inline double gf__mul_dd(double ah, double al, double bh, double bl)
{
    double p, e;
    gf__two_prod(ah, bh, &p, &e);
    return p + (e + (ah * bl + al * bh));
}

/* sin and cos of z = zh + zl, |zh| <= pi/4 (1 + 2^-21), |zl| <= ulp(zh), as
 * unevaluated sums hi + lo.  Kernels sin z = z + z^3 KS(z^2) and
 * cos z = 1 - z^2/2 + z^4 KC(z^2) from tools/gen_coeffs.py (relative error
 * < 6e-17 of the small terms); zl enters to first order.  The leading term
 * is added error-free, so hi + lo is within 2^-56 relative of sin/cos. */
static inline void gf__sincos_dd(double zh, double zl, double *sh, double *sl, double *ch,
                                 double *cl)
{
    double w = zh * zh, hz = 0.5 * w, r = 1.0 - hz;
    double ps = gf__poly(gf__sin_k, GF__LEN(gf__sin_k), w);
    double pc = gf__poly(gf__cos_k, GF__LEN(gf__cos_k), w);
    gf__fast_two_sum(zh, zh * w * ps + zl * r, sh, sl);
    /* 1 - hz drops the bits of hz below ulp(1): (1 - r) - hz recovers them */
    gf__fast_two_sum(r, ((1.0 - r) - hz) + (w * w * pc - zh * zl), ch, cl);
}

/* ------------------------------------------------------------------------ */
/* Bessel functions J0 J1 Y0 Y1: modulus and phase                           */
/* ------------------------------------------------------------------------ */
/* For x >= 1 and n = 0, 1 write J_n + i Y_n = M_n e^{i theta_n} with
 *   M_n^2 = (2/(pi x)) (1 + F_n(x)),   theta_n = x - (2n+1) pi/4 + phi_n(x).
 * F_n and phi_n are smooth, slowly varying and small (|F| < 0.26,
 * |phi| < 0.45), with no cancellation anywhere; they are tabulated as
 *   1 <= x < 32: 20 quarter-octave pieces, polynomials in x - mid,
 *   x >= 32:     F = s A(s), phi = B(s)/x with s = 1/x^2,
 * with verified errors |dF| < 1.4e-17 and |dphi| < 2.3e-17 (gen_coeffs.py).
 * Then J_n = M_n cos theta_n, Y_n = M_n sin theta_n, evaluated so that
 * only the final product is rounded:
 *   theta is reduced by Cody-Waite (pi/4 in three parts, k < 2^23) and
 *     carried as a double-double z, |z| <= pi/4: absolute error ~3e-17;
 *   sin z, cos z are double-doubles (relative error < 2^-56);
 *   M is a double-double from an exact division remainder and one Newton
 *     correction of the square root (relative error < 2^-58 + dF/2);
 *   J = M cos(theta) is one rounded product.
 * Error bound: 0.5 ulp (final rounding) + ~0.4 ulp (dF, dphi, the kernels),
 * so <= 1 ulp where |f| ~ M; near a zero the absolute error is
 * <= M (|dphi| + 2^-60) ~ 3e-17 M, far below the 4e-16 env required.
 * For x >= 2^22 (k would reach 2^23) the phase uses libm's sin and cos of x
 * and plain products: ~2 ulp absolute, outside the verified range. */

/* F_n(x), phi_n(x) for x >= 2, and a cheap estimate of phi (within 0.01:
   the piece's value at its mid-point, or the leading asymptotic term) that
   lets the argument reduction start before the polynomials finish. */
static inline void gf__modphase(int n, double x, double *F, double *phi, double *phi_est)
{
    if (x < 32.0) {
        double v;
        int i = gf__piece(x, 1, &v);
        const double *f = n == 0 ? gf__F0_tab[i] : gf__F1_tab[i];
        const double *p = n == 0 ? gf__P0_tab[i] : gf__P1_tab[i];
        *phi_est = p[0];
        if (n == 0) {
            *F = gf__poly(f, GF__LEN(gf__F0_tab[0]), v);
            *phi = gf__poly(p, GF__LEN(gf__P0_tab[0]), v);
        } else {
            *F = gf__poly(f, GF__LEN(gf__F1_tab[0]), v);
            *phi = gf__poly(p, GF__LEN(gf__P1_tab[0]), v);
        }
    } else {
        double t = 1.0 / x, s = t * t;
        const double *b = n == 0 ? gf__B0_asy : gf__B1_asy;
        *phi_est = t * b[0];
        if (n == 0) {
            *F = s * gf__poly(gf__A0_asy, GF__LEN(gf__A0_asy), s);
            *phi = t * gf__poly(b, GF__LEN(gf__B0_asy), s);
        } else {
            *F = s * gf__poly(gf__A1_asy, GF__LEN(gf__A1_asy), s);
            *phi = t * gf__poly(b, GF__LEN(gf__B1_asy), s);
        }
    }
}

/* cos and sin of theta = x - sigma pi/4 + phi (sigma = 1 or 3),
 * 2 <= x < 2^22, as double-doubles {hi, lo}.  The quadrant comes from
 * phi_est (|phi - phi_est| < 0.01), so |z| < pi/4 + 0.01, inside the
 * kernels' interval. */
static inline void gf__phase_cs(double x, double phi, double phi_est, int sigma, double c[2],
                                double s[2])
{
    static const double sign_c[4] = {1.0, -1.0, -1.0, 1.0};
    static const double sign_s[4] = {1.0, 1.0, -1.0, -1.0};
    /* nearest integer q to theta / (pi/2); k = 2q + sigma; z = x - k pi/4 + phi */
    double t = (x + phi_est) * GF__TWO_OVER_PI - 0.5 * (double)sigma;
    long q = (long)(t + 8.5) - 8; /* t > -8: rounds to nearest without floor() */
    double k = (double)(2 * q + sigma);
    double r1 = x - k * GF__PIO4_1; /* exact: k P1 is exact and Sterbenz applies */
    double r, e, zh, zl, e2, sc[2][2];
    int odd = (int)(q & 1), quad = (int)(q & 3);
    gf__two_sum(r1, -k * GF__PIO4_2, &r, &e); /* k P2 exact */
    e -= k * GF__PIO4_3;
    gf__two_sum(r, phi, &zh, &e2);
    gf__fast_two_sum(zh, e2 + e, &zh, &zl);
    gf__sincos_dd(zh, zl, &sc[1][0], &sc[1][1], &sc[0][0], &sc[0][1]);
    /* quadrant by table look-up, not branches: q is random in a benchmark
       and a mispredicted branch costs as much as the kernel */
    c[0] = sc[odd][0] * sign_c[quad];
    c[1] = sc[odd][1] * sign_c[quad];
    s[0] = sc[1 - odd][0] * sign_s[quad];
    s[1] = sc[1 - odd][1] * sign_s[quad];
}

/* M_n(x) = sqrt(2 (1 + F) / (pi x)) as a double-double, 1 <= x < 2^22. */
static inline void gf__modulus_dd(double x, double F, double *mh, double *ml)
{
    double y = GF__TWO_OVER_PI / x, p, pe, yl, yh, ye, m, m2, m2e;
    gf__two_prod(y, x, &p, &pe);
    yl = (((GF__TWO_OVER_PI - p) - pe) + GF__TWO_OVER_PI_LO) / x; /* y + yl = 2/(pi x) */
    gf__two_sum(y, y * F, &yh, &ye);                               /* times (1 + F) */
    ye += yl * (1.0 + F);
    m = sqrt(yh);
    gf__two_prod(m, m, &m2, &m2e);
    *mh = m;
    *ml = (((yh - m2) - m2e) + ye) / (2.0 * m); /* Newton: sqrt(a) ~ m + (a - m^2)/2m */
}

/* J_n and Y_n (n = 0, 1) for x >= 2 (either pointer may be NULL). */
static void gf__jy_large(int n, double x, double *jn, double *yn)
{
    double F, phi, phi_est;
    gf__modphase(n, x, &F, &phi, &phi_est);
    if (x < 4194304.0) {
        double c[2], s[2], mh, ml;
        gf__phase_cs(x, phi, phi_est, 2 * n + 1, c, s);
        gf__modulus_dd(x, F, &mh, &ml);
        if (jn) *jn = gf__mul_dd(mh, ml, c[0], c[1]);
        if (yn) *yn = gf__mul_dd(mh, ml, s[0], s[1]);
    } else {
        /* theta = x + a, a = phi - sigma pi/4 */
        double a = phi - (double)(2 * n + 1) * (GF__PIO4_1 + GF__PIO4_2);
        double ca = cos(a), sa = sin(a), cx = cos(x), sx = sin(x);
        double m = x < 1e300 ? sqrt(((1.0 + F) * GF__TWO_OVER_PI) / x)
                             : sqrt((1.0 + F) * GF__TWO_OVER_PI) / sqrt(x);
        if (jn) *jn = m * (cx * ca - sx * sa);
        if (yn) *yn = m * (sx * ca + cx * sa);
    }
}

/* Small x (0 <= x < 1), t = x^2, polynomials from tools/gen_coeffs.py:
 *   J0 = P0(t)                      relative error < 2e-18 before rounding
 *   J1 = x P1(t)                    relative error < 5e-18
 *   Y0 = (2/pi) ln(x) J0 + S0(t)    absolute error of S0 < 1e-17
 *   Y1 = (2/pi) (ln(x) J1 - 1/x) + x S1(t)
 * The alternating series for J0 and J1 on [0,1] are well conditioned
 * (sum |terms| / |J| <= 1.7): <= 1.5 ulp.  Y0/Y1's log and 1/x
 * singularities are exact closed forms; S0, S1 are entire in t.  Y0
 * changes sign at 0.8936, where its error is absolute (~3e-17).
 * 1 <= x < 2: four direct pieces per function (none has a zero there),
 * relative fit error < 4e-18, constant term split in two doubles so that
 * the final addition is the only large rounding: <= 1 ulp. */
static inline double gf__j0_small(double x)
{
    return gf__poly_acc(gf__J0_small, GF__LEN(gf__J0_small), x * x);
}

static inline double gf__j1_small(double x)
{
    return x * gf__poly_acc(gf__J1_small, GF__LEN(gf__J1_small), x * x);
}

static inline double gf__y0_small(double x, double j0)
{
    /* (2/pi) ln(x) j0 as an unevaluated sum, so that the only rounding of
       the log term is the final addition (with 2/pi as a double-double) */
    double lx = log(x), p, pe, q, qe;
    gf__two_prod(GF__TWO_OVER_PI, lx, &p, &pe);
    pe += GF__TWO_OVER_PI_LO * lx;
    gf__two_prod(p, j0, &q, &qe);
    return q + ((qe + pe * j0) + gf__poly_acc(gf__S0_small, GF__LEN(gf__S0_small), x * x));
}

static inline double gf__y1_small(double x, double j1)
{
    if (x == 0.0) return -HUGE_VAL; /* avoid 0 * log(0) */
    return (GF__TWO_OVER_PI * (log(x) * j1) +
            x * gf__poly_acc(gf__S1_small, GF__LEN(gf__S1_small), x * x)) -
           GF__TWO_OVER_PI / x;
}

/* J0, J1, Y0, Y1 (which = 0..3) for 1 <= x < 2 */
static inline double gf__jy_mid(int which, double x)
{
    double v;
    int i = gf__piece(x, 0, &v);
    switch (which) {
    case 0: return gf__poly_split(gf__J0_mid[i], GF__LEN(gf__J0_mid[0]), v);
    case 1: return gf__poly_split(gf__J1_mid[i], GF__LEN(gf__J1_mid[0]), v);
    case 2: return gf__poly_split(gf__Y0_mid[i], GF__LEN(gf__Y0_mid[0]), v);
    default: return gf__poly_split(gf__Y1_mid[i], GF__LEN(gf__Y1_mid[0]), v);
    }
}

#define GF__DBL_MAX 1.7976931348623157e308

/* J0: even.  Special cases: NaN -> NaN, +-inf -> 0. */
GFDEF double gf_bessel_j0(double x)
{
    double ax = fabs(x), r;
    if (ax < 1.0) return gf__j0_small(ax);
    if (ax < 2.0) return gf__jy_mid(0, ax);
    if (!(ax <= GF__DBL_MAX)) return ax == ax ? 0.0 : x + x; /* inf, NaN */
    gf__jy_large(0, ax, &r, 0);
    return r;
}

/* J1: odd.  Special cases: NaN -> NaN, +-inf -> 0. */
GFDEF double gf_bessel_j1(double x)
{
    double ax = fabs(x), r;
    if (ax < 1.0) return gf__j1_small(x);
    if (ax < 2.0) r = gf__jy_mid(1, ax);
    else if (!(ax <= GF__DBL_MAX)) return ax == ax ? 0.0 : x + x;
    else gf__jy_large(1, ax, &r, 0);
    return x < 0.0 ? -r : r;
}

/* Y0: NaN -> NaN, x < 0 -> NaN, 0 -> -inf, +inf -> 0. */
GFDEF double gf_bessel_y0(double x)
{
    double r;
    if (!(x >= 0.0)) return GF__NAN + x;
    if (x < 1.0) return x == 0.0 ? -HUGE_VAL : gf__y0_small(x, gf__j0_small(x));
    if (x < 2.0) return gf__jy_mid(2, x);
    if (x > GF__DBL_MAX) return 0.0;
    gf__jy_large(0, x, 0, &r);
    return r;
}

/* Y1: NaN -> NaN, x < 0 -> NaN, 0 -> -inf, +inf -> 0; -inf for
   0 < x < 2/(pi DBL_MAX) where |Y1| ~ 2/(pi x) overflows. */
GFDEF double gf_bessel_y1(double x)
{
    double r;
    if (!(x >= 0.0)) return GF__NAN + x;
    if (x < 1.0) return gf__y1_small(x, gf__j1_small(x));
    if (x < 2.0) return gf__jy_mid(3, x);
    if (x > GF__DBL_MAX) return 0.0;
    gf__jy_large(1, x, 0, &r);
    return r;
}

GFDEF int gf_bessel_jy01(double x, double *j0, double *y0, double *j1, double *y1)
{
    double a = GF__NAN, b = GF__NAN, c = GF__NAN, d = GF__NAN;
    int st = GF_OK;
    if (!(x >= 0.0)) {
        st = GF_EINVAL;
    } else if (x < 1.0) {
        a = gf__j0_small(x);
        c = gf__j1_small(x);
        b = x == 0.0 ? -HUGE_VAL : gf__y0_small(x, a);
        d = gf__y1_small(x, c);
    } else if (x < 2.0) {
        a = gf__jy_mid(0, x);
        b = gf__jy_mid(2, x);
        c = gf__jy_mid(1, x);
        d = gf__jy_mid(3, x);
    } else if (x > GF__DBL_MAX) {
        a = b = c = d = 0.0;
    } else {
        gf__jy_large(0, x, &a, &b);
        gf__jy_large(1, x, &c, &d);
    }
    if (j0) *j0 = a;
    if (y0) *y0 = b;
    if (j1) *j1 = c;
    if (y1) *y1 = d;
    return st;
}

/* Zeros.  J0 vanishes where theta_0 = (s - 1/2) pi, i.e. where
 *   x + phi_0(x) = beta = (s - 1/4) pi,
 * and J1 where x + phi_1(x) = (s + 1/4) pi.  beta is formed as a
 * double-double and the equation solved by Newton with the asymptotic
 * slope 1 + phi' ~ 1 + 1/(8x^2) (resp. 1 - 3/(8x^2)); the contraction is
 * |phi' - approx| / (1 + phi') < 0.01 at the first zeros, and phi's
 * absolute error (< 3e-17) moves the root by < 0.1 ulp, so the returned
 * double is within 1 ulp (the final rounding of beta_hi + correction is
 * 0.5 ulp).  At most 12 iterations; 3 to 6 in practice. */
static double gf__bessel_zero(int n, int s)
{
    double m, bh, bl, x, dx, F, phi, slope_c = n == 0 ? 0.125 : -0.375;
    int it;
    if (s < 1) return GF__NAN;
    m = (double)s + (n == 0 ? -0.25 : 0.25);
    gf__two_prod(m, GF__PI_HI, &bh, &bl);
    bl += m * GF__PI_LO;
    x = bh;
    for (it = 0; it < 12; it++) {
        double phi_est;
        gf__modphase(n, x, &F, &phi, &phi_est);
        /* g(x) = x + phi(x) - beta, evaluated as (x - bh) - bl + phi */
        dx = -(((x - bh) - bl) + phi) / (1.0 + slope_c / (x * x));
        x += dx;
        if (fabs(dx) <= 1e-17 * x) break;
    }
    (void)F;
    return x;
}

GFDEF double gf_bessel_j0_zero(int s) { return gf__bessel_zero(0, s); }
GFDEF double gf_bessel_j1_zero(int s) { return gf__bessel_zero(1, s); }

/* ------------------------------------------------------------------------ */
/* Modified Bessel functions I0 I1                                           */
/* ------------------------------------------------------------------------ */
/* 0 <= x < 2:   I0 = P(x^2), I1 = x P(x^2); positive coefficients, so
 *               Horner adds < 1 ulp; fit error < 1.2e-18 relative.
 * 2 <= x < 64:  R_n(x) = sqrt(x) e^-x I_n(x), 20 quarter-octave pieces in
 *               x - mid, constant term as two doubles; fit error < 1.3e-17.
 * x >= 64:      R_n = Q_n(1/x), fit error < 1.3e-18.
 * Scaled:   e^-x I = R / sqrt(x)  (x >= 2) or exp(-x) P (x < 2):
 *           <= 0.5 (R) + 0.5 (sqrt) + 0.5 (div) ulp, verified <= 3 ulp.
 * Unscaled: I = e^x R / sqrt(x), as exp(x/2)^2 past 709 so that I0 only
 *           overflows where the result does (x > 713.98). */
/* c[0] + c[1] + v (c[2] + c[3] v + ...) as a double-double (c[0] dominates) */
static inline void gf__poly_split_dd(const double *c, int n, double v, double *h, double *l)
{
    gf__fast_two_sum(c[0], c[1] + v * gf__poly(c + 2, n - 2, v), h, l);
}

/* R_n(x) = sqrt(x) e^-x I_n(x), x >= 2, as a double-double. */
static inline void gf__r_scaled(int n, double x, double *h, double *l)
{
    if (x < 64.0) {
        double v;
        int i = gf__piece(x, 1, &v);
        if (n == 0) gf__poly_split_dd(gf__R0_tab[i], GF__LEN(gf__R0_tab[0]), v, h, l);
        else gf__poly_split_dd(gf__R1_tab[i], GF__LEN(gf__R1_tab[0]), v, h, l);
    } else if (n == 0) {
        gf__poly_split_dd(gf__Q0_asy, GF__LEN(gf__Q0_asy), 1.0 / x, h, l);
    } else {
        gf__poly_split_dd(gf__Q1_asy, GF__LEN(gf__Q1_asy), 1.0 / x, h, l);
    }
}

/* (rh + rl) / sqrt(x) as a double-double: the square root gets one Newton
   correction and the quotient its exact remainder. */
static inline void gf__div_sqrt_dd(double rh, double rl, double x, double *qh, double *ql)
{
    double s = sqrt(x), p, pe, sl, q, p2, pe2;
    gf__two_prod(s, s, &p, &pe);
    sl = ((x - p) - pe) / (2.0 * s); /* sqrt(x) = s + sl to 2^-104 */
    q = rh / s;
    gf__two_prod(q, s, &p2, &pe2);
    *qh = q;
    *ql = ((((rh - p2) - pe2) + rl) - q * sl) / s;
}

static double gf__bessel_i(int n, double x, int scaled)
{
    double ax = fabs(x), r;
    if (ax < 1e-20) {
        /* I0 = 1 + x^2/4, I1 = x/2 (1 + x^2/8): the x^2 terms are below an
           ulp; this also keeps the sign of I1(-0) and of subnormal x */
        if (n == 0) return scaled ? exp(-ax) : 1.0;
        return 0.5 * x;
    }
    if (ax < 2.0) {
        /* x (not |x|) multiplies I1's series so that I1(-0) = -0 */
        double t = ax * ax, h, l, e;
        if (n == 0) {
            gf__two_sum(gf__I0_small[0],
                        t * (gf__I0_small[1] + t * gf__poly(gf__I0_small + 2, GF__LEN(gf__I0_small) - 2, t)),
                        &h, &l);
        } else {
            gf__two_prod(x, gf__poly_acc(gf__I1_small, GF__LEN(gf__I1_small), t), &h, &l);
        }
        if (!scaled) return h + l;
        e = exp(-ax);
        return gf__mul_dd(e, 0.0, h, l);
    }
    if (!(ax <= GF__DBL_MAX) || (ax > 714.0 && !scaled)) {
        if (ax != ax) return x + x;
        r = scaled ? 0.0 : HUGE_VAL; /* I0(x), |I1(x)| > DBL_MAX beyond 713.99 */
    } else if (ax > 1e300) {
        /* beyond the verified range: avoid the split products overflowing */
        double rh, rl;
        gf__r_scaled(n, ax, &rh, &rl);
        r = rh / sqrt(ax);
    } else {
        double rh, rl, qh, ql;
        gf__r_scaled(n, ax, &rh, &rl);
        gf__div_sqrt_dd(rh, rl, ax, &qh, &ql);
        if (scaled) {
            r = qh + ql;
        } else if (ax < 600.0) {
            r = gf__mul_dd(exp(ax), 0.0, qh, ql);
        } else if (ax < 709.0) {
            /* Dekker's split needs |factor| < 2^995: scale by 2^-128 exactly */
            r = gf__mul_dd(exp(ax) * 2.938735877055719e-39, 0.0, qh, ql) * 3.402823669209385e38;
        } else {
            double h = exp(0.5 * ax); /* exp(ax) itself would overflow first */
            r = gf__mul_dd(h, 0.0, qh, ql) * h;
        }
    }
    return (n == 1 && x < 0.0) ? -r : r;
}

GFDEF double gf_bessel_i0(double x) { return gf__bessel_i(0, x, 0); }
GFDEF double gf_bessel_i1(double x) { return gf__bessel_i(1, x, 0); }
GFDEF double gf_bessel_i0_scaled(double x) { return gf__bessel_i(0, x, 1); }
GFDEF double gf_bessel_i1_scaled(double x) { return gf__bessel_i(1, x, 1); }

/* ------------------------------------------------------------------------ */
/* Root finding                                                              */
/* ------------------------------------------------------------------------ */

static inline int gf__finite(double x) { return x - x == 0.0; } /* false for NaN, inf */

static int gf__root_args_ok(double a, double b, double abs_tol, double rel_tol, int max_iter)
{
    return gf__finite(a) && gf__finite(b) && gf__finite(abs_tol) && gf__finite(rel_tol) &&
           abs_tol >= 0.0 && rel_tol >= 0.0 && max_iter >= 1;
}

static void gf__root_fill(gf_root_result *out, double x, double fx, double lo, double hi, int it)
{
    out->root = x;
    out->f_root = fx;
    out->lo = lo < hi ? lo : hi;
    out->hi = lo < hi ? hi : lo;
    out->iterations = it;
}

/* Brent (1973): keep a bracket [b, c] with b the best point; try inverse
 * quadratic interpolation (or the secant when only two points are distinct),
 * accept it only if it lands well inside the bracket and shrinks faster
 * than the step before last, else bisect.  Chosen over Chandrupatla and ITP
 * because it is what GSL's gsl_root_fsolver_brent does (the tests compare
 * evaluation counts) and its worst case is bounded: after at most
 * ~ 4 log2(|b - a| / tol) steps without progress it bisects.
 * Tolerance per step: tol1 = abs_tol + rel_tol |b| + 2 eps |b| + DBL_TRUE_MIN,
 * so a zero tolerance still ends at full precision. */
GFDEF int gf_root_brent(gf_fn f, void *ctx, double a, double b, double abs_tol,
                        double rel_tol, int max_iter, gf_root_result *out)
{
    double fa, fb, fc, c, d, e;
    int it = 0;
    if (!out) return GF_EINVAL;
    gf__root_fill(out, GF__NAN, GF__NAN, GF__NAN, GF__NAN, 0);
    if (!f || !gf__root_args_ok(a, b, abs_tol, rel_tol, max_iter)) return GF_EINVAL;
    fa = f(a, ctx);
    fb = f(b, ctx);
    if (fa != fa || fb != fb) return GF_EINVAL;
    if (fa == 0.0) { gf__root_fill(out, a, fa, a, a, 0); return GF_OK; }
    if (fb == 0.0) { gf__root_fill(out, b, fb, b, b, 0); return GF_OK; }
    if ((fa > 0.0) == (fb > 0.0)) return GF_EINVAL;
    c = a; fc = fa; d = e = b - a;
    for (;;) {
        double tol1, m;
        if ((fb > 0.0) == (fc > 0.0)) { c = a; fc = fa; d = e = b - a; }
        if (fabs(fc) < fabs(fb)) { a = b; b = c; c = a; fa = fb; fb = fc; fc = fa; }
        tol1 = 0.5 * (abs_tol + rel_tol * fabs(b)) + 2.0 * 2.220446049250313e-16 * fabs(b) +
               4.9406564584124654e-324;
        m = 0.5 * (c - b);
        gf__root_fill(out, b, fb, b, c, it);
        if (fabs(m) <= tol1 || fb == 0.0) return GF_OK;
        if (it >= max_iter) return GF_ENOCONV;
        if (fabs(e) >= tol1 && fabs(fa) > fabs(fb)) {
            double p, q, r, sr = fb / fa;
            if (a == c) { /* secant */
                p = 2.0 * m * sr;
                q = 1.0 - sr;
            } else {      /* inverse quadratic interpolation */
                q = fa / fc;
                r = fb / fc;
                p = sr * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
                q = (q - 1.0) * (r - 1.0) * (sr - 1.0);
            }
            if (p > 0.0) q = -q; else p = -p;
            if (2.0 * p < 3.0 * m * q - fabs(tol1 * q) && p < fabs(0.5 * e * q)) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += fabs(d) > tol1 ? d : (m > 0.0 ? tol1 : -tol1);
        fb = f(b, ctx);
        it++;
        if (fb != fb) { gf__root_fill(out, GF__NAN, GF__NAN, b, c, it); return GF_EINVAL; }
    }
}

/* Safeguarded Newton: the bracket [lo, hi] (f(lo) < 0 < f(hi)) always holds
 * the root; the Newton step is used only when it lands strictly inside and
 * is at most half the step before last (so |f| falls fast), otherwise the
 * bracket is bisected.  Each bisection halves the bracket, so at most
 * ~ 1100 + (steps that are Newton) evaluations are possible; max_iter caps
 * the total. */
GFDEF int gf_root_newton(gf_fdf fdf, void *ctx, double x0, double a, double b,
                         double abs_tol, double rel_tol, int max_iter, gf_root_result *out)
{
    double fa, fb, da, db, lo, hi, x, fx, dfx, dx, dx_old;
    int it = 0;
    if (!out) return GF_EINVAL;
    gf__root_fill(out, GF__NAN, GF__NAN, GF__NAN, GF__NAN, 0);
    if (!fdf || !gf__root_args_ok(a, b, abs_tol, rel_tol, max_iter) || x0 != x0) return GF_EINVAL;
    fdf(a, ctx, &fa, &da);
    fdf(b, ctx, &fb, &db);
    if (fa != fa || fb != fb) return GF_EINVAL;
    if (fa == 0.0) { gf__root_fill(out, a, fa, a, a, 0); return GF_OK; }
    if (fb == 0.0) { gf__root_fill(out, b, fb, b, b, 0); return GF_OK; }
    if ((fa > 0.0) == (fb > 0.0)) return GF_EINVAL;
    if (fa < 0.0) { lo = a; hi = b; } else { lo = b; hi = a; }
    x = x0;
    if (!((x > a && x < b) || (x > b && x < a))) x = 0.5 * (a + b);
    dx_old = fabs(b - a);
    dx = dx_old;
    fdf(x, ctx, &fx, &dfx);
    it = 1;
    for (;;) {
        double tol, xn;
        if (fx != fx) { gf__root_fill(out, GF__NAN, GF__NAN, lo, hi, it); return GF_EINVAL; }
        if (fx == 0.0) { gf__root_fill(out, x, fx, x, x, it); return GF_OK; }
        if (fx < 0.0) lo = x; else hi = x;
        gf__root_fill(out, x, fx, lo, hi, it);
        tol = abs_tol + rel_tol * fabs(x) + 2.220446049250313e-16 * fabs(x) + 4.9406564584124654e-324;
        if (fabs(hi - lo) <= 2.0 * tol) return GF_OK;
        if (it >= max_iter) return GF_ENOCONV;
        xn = x - fx / dfx;
        if (gf__finite(xn) && fabs(xn - x) <= tol && xn >= (lo < hi ? lo : hi) &&
            xn <= (lo < hi ? hi : lo)) {
            /* converged: the step is within tolerance and stays in the closed
               bracket (x itself may be an end of it, so the strict test below
               would reject this step and bisect for nothing) */
            x = xn;
            fdf(x, ctx, &fx, &dfx);
            it++;
            if (fx != fx) { gf__root_fill(out, GF__NAN, GF__NAN, lo, hi, it); return GF_EINVAL; }
            gf__root_fill(out, x, fx, lo, hi, it);
            return GF_OK;
        }
        if (gf__finite(xn) && ((xn > lo && xn < hi) || (xn > hi && xn < lo)) &&
            fabs(xn - x) <= 0.5 * fabs(dx_old)) {
            dx_old = dx;
            dx = xn - x;
            x = xn;
        } else {
            dx_old = dx;
            dx = 0.5 * (hi - lo);
            x = lo + dx;
        }
        if (fabs(dx) <= tol) {
            /* converged on the step; report the point with the new value */
            fdf(x, ctx, &fx, &dfx);
            it++;
            if (fx != fx) { gf__root_fill(out, GF__NAN, GF__NAN, lo, hi, it); return GF_EINVAL; }
            gf__root_fill(out, x, fx, lo, hi, it);
            return GF_OK;
        }
        fdf(x, ctx, &fx, &dfx);
        it++;
    }
}

/* ------------------------------------------------------------------------ */
/* Quadrature                                                                */
/* ------------------------------------------------------------------------ */

GFDEF int gf_quad_gauss_legendre(gf_fn f, void *ctx, double a, double b, int n, int panels,
                                 double *result)
{
    const double *xs, *ws;
    double h, sum = 0.0;
    int p, i, half;
    if (!result) return GF_EINVAL;
    *result = GF__NAN;
    switch (n) {
    case 4: xs = gf__gl4_x; ws = gf__gl4_w; break;
    case 8: xs = gf__gl8_x; ws = gf__gl8_w; break;
    case 16: xs = gf__gl16_x; ws = gf__gl16_w; break;
    case 32: xs = gf__gl32_x; ws = gf__gl32_w; break;
    default: return GF_EINVAL;
    }
    if (!f || panels < 1 || !gf__finite(a) || !gf__finite(b)) return GF_EINVAL;
    half = n / 2;
    h = (b - a) / (double)panels;
    for (p = 0; p < panels; p++) {
        double mid = a + ((double)p + 0.5) * h, r = 0.5 * h, s = 0.0;
        for (i = 0; i < half; i++) {
            double d = r * xs[i];
            s += ws[i] * (f(mid - d, ctx) + f(mid + d, ctx));
        }
        sum += r * s;
    }
    if (!gf__finite(sum)) return GF_EINVAL;
    *result = sum;
    return GF_OK;
}

/* ======================================================================== */
/* The flow model (Louge 2003).  d = 1, g = 1 throughout.                    */
/* ======================================================================== */

#define GF__A2 4.250768916459731          /* 4 (1 + 9 pi/32) / sqrt(pi), Eq. (16) */
#define GF__SQRT_PI 1.7724538509055159
#define GF__PI 3.141592653589793
#define GF__PIO4 0.7853981633974483
#define GF__NU_F 0.49                     /* Eq. (12)-(13) */
#define GF__NU_C 0.64
#define GF__HALF_PI 1.5707963267948966

static inline double gf__a3(double e_eff) { return 24.0 * (1.0 - e_eff) / GF__SQRT_PI; } /* (18) */

GFDEF double gf_g12(double nu)
{
    /* Eq. (12) below nu_f, Torquato's (13) above */
    if (!(nu >= 0.0 && nu < GF__NU_C)) return GF__NAN;
    if (nu <= GF__NU_F) return (2.0 - nu) / (2.0 * (1.0 - nu) * (1.0 - nu) * (1.0 - nu));
    return (2.0 - GF__NU_F) * (GF__NU_C - GF__NU_F) /
           (2.0 * (1.0 - GF__NU_F) * (1.0 - GF__NU_F) * (1.0 - GF__NU_F) * (GF__NU_C - nu));
}

static void gf__nu_cubic(double nu, void *ctx, double *f, double *df)
{
    /* nu^2 (2 - nu) - 2 y (1 - nu)^3 = 0  <=>  nu^2 g12(nu) = y, Eq. (12) */
    double y = *(const double *)ctx, om = 1.0 - nu;
    *f = nu * nu * (2.0 - nu) - 2.0 * y * om * om * om;
    *df = nu * (4.0 - 3.0 * nu) + 6.0 * y * om * om;
}

GFDEF int gf_nu_from_pressure(double y, double *nu)
{
    /* y_f = nu_f^2 g12(nu_f): below it Eq. (12) applies (a cubic, solved by
       safeguarded Newton on [0, nu_f]); above it Eq. (13), where
       nu^2 / (nu_c - nu) = K y is a quadratic with the stable root below. */
    const double om = 1.0 - GF__NU_F;
    const double y_f = GF__NU_F * GF__NU_F * (2.0 - GF__NU_F) / (2.0 * om * om * om);
    if (!nu) return GF_EINVAL;
    *nu = GF__NAN;
    if (!(y >= 0.0)) return GF_EINVAL;
    if (y > GF__DBL_MAX) { *nu = GF__NU_C; return GF_OK; }
    if (y >= y_f) {
        double K = 2.0 * om * om * om / ((2.0 - GF__NU_F) * (GF__NU_C - GF__NU_F)), ky = K * y;
        *nu = 2.0 * ky * GF__NU_C / (ky + sqrt(ky * ky + 4.0 * ky * GF__NU_C));
        if (*nu >= GF__NU_C) *nu = GF__NU_C * (1.0 - 2.220446049250313e-16); /* y ~ DBL_MAX */
        return GF_OK;
    }
    if (y == 0.0) { *nu = 0.0; return GF_OK; }
    {
        gf_root_result r;
        double yy = y, x0 = sqrt(y); /* nu^2 ~ y for small y */
        int st = gf_root_newton(gf__nu_cubic, &yy, x0 < GF__NU_F ? x0 : 0.5 * GF__NU_F, 0.0,
                                GF__NU_F, 0.0, 4.0 * 2.220446049250313e-16, 100, &r);
        if (st != GF_OK) return st;
        *nu = r.root;
    }
    return GF_OK;
}

/* Material checks and the quantities every relation uses. */
typedef struct {
    double mu, a1, a3, A, sqrtA;  /* A = a1 a3 */
    double tan_min, tan_max, tan_maxb;
} gf__mat;

static int gf__mat_init(const gf_material *m, gf__mat *q)
{
    double mu, e, a1;
    if (!m) return GF_EINVAL;
    mu = m->mu_e;
    e = m->e_eff;
    a1 = m->a1;
    if (!(gf__finite(mu) && gf__finite(e) && gf__finite(a1))) return GF_EINVAL;
    if (!(mu > 0.0 && e > 0.0 && e < 1.0 && a1 > 0.0)) return GF_EINVAL;
    q->mu = mu;
    q->a1 = a1;
    q->a3 = gf__a3(e);
    q->A = a1 * q->a3;
    q->sqrtA = sqrt(q->A);
    /* Eq. (25) takes the smaller root of (23); it is the physical one (zero
       at alpha_max) only when 2 mu_E < sqrt(a1 a3). */
    if (!(2.0 * mu < q->sqrtA)) return GF_EINVAL;
    q->tan_min = mu / (1.0 + 4.0 * mu * mu / q->A); /* (24) */
    q->tan_max = 0.25 * q->sqrtA;                   /* (26) */
    q->tan_maxb = q->A / (8.0 * mu);                /* (47) */
    return GF_OK;
}

GFDEF int gf_material_check(const gf_material *m)
{
    gf__mat q;
    return gf__mat_init(m, &q);
}

GFDEF int gf_material_from_limits(double alpha_min, double alpha_max, double a1, gf_material *out)
{
    double T, tm, mu, e;
    if (!out) return GF_EINVAL;
    out->mu_e = out->e_eff = GF__NAN;
    out->a1 = a1;
    if (!(alpha_min > 0.0 && alpha_min < alpha_max && alpha_max < GF__HALF_PI)) return GF_EINVAL;
    if (!(a1 > 0.0 && gf__finite(a1))) return GF_EINVAL;
    T = tan(alpha_max);
    tm = tan(alpha_min);
    /* (52), rationalised: 2 (T/tm)(T - sqrt(T^2 - tm^2)) = 2 T tm / (T + sqrt(...)) */
    mu = 2.0 * T * tm / (T + sqrt((T - tm) * (T + tm)));
    e = 1.0 - 2.0 * GF__SQRT_PI / (3.0 * a1) * T * T; /* (53) */
    if (!(e > 0.0)) return GF_EINVAL;
    out->mu_e = mu;
    out->e_eff = e;
    return gf_material_check(out);
}

GFDEF int gf_flow_limits(const gf_material *m, gf_limits *out)
{
    gf__mat q;
    int st;
    if (!out) return GF_EINVAL;
    out->alpha_min = out->alpha_max = out->alpha_max_basal = GF__NAN;
    st = gf__mat_init(m, &q);
    if (st != GF_OK) return st;
    out->alpha_min = atan(q.tan_min);
    out->alpha_max = atan(q.tan_max);
    out->alpha_max_basal = atan(q.tan_maxb);
    return GF_OK;
}

/* m^2 of Eq. (45) */
static inline double gf__m2(const gf__mat *q, double t)
{
    return q->a3 / (2.0 * GF__A2) * (1.0 - q->A / (4.0 * q->mu) * (1.0 / t - 1.0 / q->mu));
}

static int gf__alpha_ok(double alpha) { return alpha > 0.0 && alpha < GF__HALF_PI; }

GFDEF int gf_h_stop(const gf_material *m, double alpha, double *h_stop)
{
    gf__mat q;
    double t;
    int st;
    if (!h_stop) return GF_EINVAL;
    *h_stop = GF__NAN;
    st = gf__mat_init(m, &q);
    if (st != GF_OK) return st;
    if (!gf__alpha_ok(alpha)) return GF_EINVAL;
    t = tan(alpha);
    if (t <= q.tan_min) { *h_stop = HUGE_VAL; return GF_ESTOPS; }
    if (t > q.tan_maxb) return GF_EACCEL;
    *h_stop = GF__J01 / sqrt(gf__m2(&q, t)); /* (46) */
    return GF_OK;
}

typedef struct { double kappa, m; } gf__hs_ctx;

static double gf__hstop_agitated_fn(double y, void *ctx)
{
    const gf__hs_ctx *c = (const gf__hs_ctx *)ctx;
    return c->kappa * gf_bessel_j0(y) - c->m * gf_bessel_j1(y); /* (56), y = m h'_stop */
}

GFDEF int gf_h_stop_agitated(const gf_material *m, double alpha, const gf_base *base, double *h_stop)
{
    gf__mat q;
    gf__hs_ctx c;
    gf_root_result r;
    double t, sin_th, cos_th;
    int st;
    if (!h_stop) return GF_EINVAL;
    *h_stop = GF__NAN;
    st = gf__mat_init(m, &q);
    if (st != GF_OK) return st;
    if (!gf__alpha_ok(alpha) || !base) return GF_EINVAL;
    if (!(base->d_b > 0.0 && gf__finite(base->d_b) && base->delta >= 0.0 && gf__finite(base->delta)))
        return GF_EINVAL;
    if (!(base->e_w >= 0.0 && base->e_w < 1.0)) return GF_EINVAL;
    sin_th = (1.0 - base->d_b + base->delta) / (1.0 + base->d_b); /* bump geometry, Sec. VII */
    if (!(sin_th > 0.0 && sin_th <= 1.0)) return GF_EINVAL;
    t = tan(alpha);
    if (t <= q.tan_min) { *h_stop = HUGE_VAL; return GF_ESTOPS; }
    if (t > q.tan_maxb) return GF_EACCEL;
    cos_th = sqrt((1.0 - sin_th) * (1.0 + sin_th));
    /* (55): (1 - cos)/sin^2 = 1/(1 + cos), which has no 0/0 */
    c.kappa = 4.0 / GF__A2 * sqrt(2.0 / GF__PI) * (1.0 - base->e_w) / (1.0 + cos_th);
    c.m = sqrt(gf__m2(&q, t));
    /* kappa J0 - m J1 falls from kappa > 0 at 0 to -m J1(j01) < 0 at j01,
       monotonically (J0/J1 decreases there): one root */
    st = gf_root_brent(gf__hstop_agitated_fn, &c, 0.0, GF__J01, 0.0, 4.0 * 2.220446049250313e-16,
                       200, &r);
    if (st != GF_OK) return st;
    *h_stop = r.root / c.m;
    return GF_OK;
}

/* ---- phases: theta_n(x) with J_n + i Y_n = M_n e^{i theta_n}, x > 0 ----
 * theta_0 and theta_1 increase monotonically from -pi/2 (x -> 0); their
 * derivative is 2 / (pi x M_n^2) (the Wronskian).  Equation (51) and the
 * h_min condition become equations between phases, each with exactly one
 * root, which is what makes the basal-layer solution unambiguous. */
static void gf__theta(int n, double x, double *th, double *dth, double *mod)
{
    if (x <= 0.0) {
        *th = -GF__HALF_PI;
        *dth = 0.0;
        *mod = HUGE_VAL;
    } else if (x >= 2.0) {
        double F, phi, est;
        gf__modphase(n, x, &F, &phi, &est);
        *th = (x - (double)(2 * n + 1) * GF__PIO4) + phi;
        *dth = 1.0 / (1.0 + F);
        *mod = sqrt(GF__TWO_OVER_PI * (1.0 + F) / x);
    } else {
        double j, y, m2;
        if (n == 0) {
            j = x < 1.0 ? gf__j0_small(x) : gf__jy_mid(0, x);
            y = x < 1.0 ? gf__y0_small(x, j) : gf__jy_mid(2, x);
        } else {
            j = x < 1.0 ? gf__j1_small(x) : gf__jy_mid(1, x);
            y = x < 1.0 ? gf__y1_small(x, j) : gf__jy_mid(3, x);
        }
        m2 = j * j + y * y;
        *th = atan2(y, j); /* J_n > 0 on (0, 2): the principal value is continuous */
        *dth = GF__TWO_OVER_PI / (x * m2);
        *mod = sqrt(m2);
    }
}

typedef struct { int n; double target; } gf__theta_ctx;

static void gf__theta_fdf(double x, void *ctx, double *f, double *df)
{
    const gf__theta_ctx *c = (const gf__theta_ctx *)ctx;
    double th, mod;
    gf__theta(c->n, x, &th, df, &mod);
    *f = th - c->target;
}

/* x with theta_n(x) = target, on the bracket [lo, hi] */
static int gf__theta_inverse(int n, double target, double lo, double hi, double x0, double *x)
{
    gf__theta_ctx c;
    gf_root_result r;
    int st;
    c.n = n;
    c.target = target;
    st = gf_root_newton(gf__theta_fdf, &c, x0, lo, hi, 0.0, 4.0 * 2.220446049250313e-16, 100, &r);
    *x = r.root;
    return st;
}

/* J0 and Y0 at x > 0 */
static void gf__jy0(double x, double *j, double *y)
{
    if (x < 1.0) {
        *j = gf__j0_small(x);
        *y = gf__y0_small(x, *j);
    } else if (x < 2.0) {
        *j = gf__jy_mid(0, x);
        *y = gf__jy_mid(2, x);
    } else {
        gf__jy_large(0, x, j, y);
    }
}

/* The basal-layer agitation (48) up to a constant: with J0(X) = rho cos T,
 * Y0(X) = rho sin T (rho = M0(X), T = theta_0(X)),
 *   W(x) = Y0(X) J0(x) - J0(X) Y0(x) = rho M0(x) sin(T - theta_0(x)),
 * and for x >= 2, T - theta_0(x) = (X - x) + phi_0(X) - phi_0(x) is formed
 * from the offset X - x directly, so that W keeps its relative accuracy at
 * large X, where an absolute error of ulp(X) in x would otherwise become a
 * phase error. */
typedef struct {
    double X, rho, phiX, j0X, y0X;
} gf__basal;

static void gf__basal_init(gf__basal *c, double X)
{
    double F, est;
    c->X = X;
    gf__jy0(X, &c->j0X, &c->y0X);
    gf__modphase(0, X, &F, &c->phiX, &est); /* X > j01 > 2 */
    c->rho = sqrt(GF__TWO_OVER_PI * (1.0 + F) / X);
}

/* W at x = X - v (v >= 0 exact) */
static double gf__basal_w(const gf__basal *c, double x, double v)
{
    if (x >= 2.0) {
        double F, phi, est;
        gf__modphase(0, x, &F, &phi, &est);
        return c->rho * sqrt(GF__TWO_OVER_PI * (1.0 + F) / x) * sin(v + (c->phiX - phi));
    } else {
        double j, y;
        gf__jy0(x, &j, &y);
        return c->y0X * j - c->j0X * y;
    }
}

/* int_a^X W(x) dx, 0 < a <= X (Eqs. 20 and 48 integrated over the basal
 * layer).  Two Gauss-Legendre rules, chosen for the analyticity of W:
 *  a >= 2: in v = X - x on [0, X - a] (X - a <= j01 / ... <= 2.41).  The
 *    only singularity of W is x = 0, at distance >= a from the interval, so
 *    the Bernstein ellipse parameter is rho_B >= 2a/(X - a) + ...: order 16
 *    gives rho_B^-32 < 1e-17 for a >= 2, order 8 gives < 1e-18 for a >= 10.
 *  a < 2 (alpha near alpha_min or h near h_min): in u = ln x, where
 *    x W(x) is entire (Y0's logarithm becomes polynomial in u); panels of
 *    width <= 3 in u, order 16 each: < 1e-14 measured even for a = 3e-4. */
static double gf__basal_integral(const gf__basal *c, double a)
{
    double sum = 0.0;
    int i;
    if (a >= 2.0) {
        double r = 0.5 * (c->X - a);
        if (a >= 10.0) {
            for (i = 0; i < 4; i++) {
                double d = r * gf__gl8_x[i], vp = r + d, vm = r - d;
                sum += gf__gl8_w[i] * (gf__basal_w(c, c->X - vp, vp) + gf__basal_w(c, c->X - vm, vm));
            }
        } else {
            for (i = 0; i < 8; i++) {
                double d = r * gf__gl16_x[i], vp = r + d, vm = r - d;
                sum += gf__gl16_w[i] * (gf__basal_w(c, c->X - vp, vp) + gf__basal_w(c, c->X - vm, vm));
            }
        }
        return r * sum;
    } else {
        double la = log(a), lX = log(c->X), width = lX - la;
        int p, panels = 1 + (int)(width / 3.0);
        if (panels > 16) panels = 16; /* a > X e^-48: beyond any flow */
        for (p = 0; p < panels; p++) {
            double lo = la + width * (double)p / (double)panels;
            double hi = la + width * (double)(p + 1) / (double)panels;
            double mid = 0.5 * (lo + hi), r = 0.5 * (hi - lo), s = 0.0;
            for (i = 0; i < 8; i++) {
                double d = r * gf__gl16_x[i], xp = exp(mid + d), xm = exp(mid - d);
                s += gf__gl16_w[i] * (xp * gf__basal_w(c, xp, c->X - xp) + xm * gf__basal_w(c, xm, c->X - xm));
            }
            sum += r * s;
        }
        return sum;
    }
}

/* int_0^y I0(t) dt = sum (y/2)^(2j) y / ((2j+1) (j!)^2), y <= lambda0 (terms
 * fall by > 3.5 from the second on: 20 terms reach 1e-17 relative) */
static double gf__int_i0(double y)
{
    double q = 0.25 * y * y, term = y, sum = y;
    int j;
    for (j = 1; j < 20; j++) {
        term *= q / ((double)j * (double)j);
        sum += term / (double)(2 * j + 1);
    }
    return sum;
}

static void gf__flow_fill_nan(gf_flow *f)
{
    double nan = GF__NAN;
    f->eta_core = f->xi_core = f->nu_core = f->k = f->ell = nan;
    f->m = f->eta_b = f->xi_b = f->h_stop = f->h_min = f->b = nan;
    f->u_b = f->u_surface = f->ubar = f->ubar_ratio = f->beta = f->flow_rate = nan;
    f->flux_error_surface = f->flux_error_basal = nan;
    f->w_core = f->w_surf = f->w1 = f->w2 = f->u_ell = nan;
}

static int gf__flow_done(gf_flow *f, int st)
{
    f->status = st;
    return st;
}

GFDEF int gf_flow_solve(const gf_material *mat, double alpha, double h, gf_flow *out)
{
    gf__mat q;
    double t, sa, x_ell, th, dth, mod, target, X, xb, j0X, y0X, m1b, K, sb, c4;
    gf__basal bas;
    int st;
    if (!out) return GF_EINVAL;
    gf__flow_fill_nan(out);
    out->alpha = alpha;
    out->h = h;
    if (mat) out->material = *mat;
    else out->material.mu_e = out->material.e_eff = out->material.a1 = GF__NAN;
    st = gf__mat_init(mat, &q);
    if (st != GF_OK || !gf__alpha_ok(alpha) || !(h > 0.0 && h <= GF__DBL_MAX)) {
        gf__flow_fill_nan(out);
        return gf__flow_done(out, GF_EINVAL);
    }
    t = tan(alpha);
    sa = sin(alpha);
    if (t <= q.tan_min) return gf__flow_done(out, GF_ESTOPS);

    /* basal flow, Sec. V: eta_b (44), Xi_b = (1 - eta_b) C with C = a1 a3/(8 mu), m (45), (46) */
    if (t <= q.tan_maxb) {
        out->eta_b = q.mu / t - 8.0 * q.mu * q.mu / q.A;
        out->xi_b = (1.0 - out->eta_b) * t / (1.0 - out->eta_b * t / q.mu);
        out->m = sqrt(gf__m2(&q, t));
        out->h_stop = GF__J01 / out->m;
    }
    if (t >= q.tan_max) return gf__flow_done(out, GF_EACCEL);

    /* core, Sec. III: (25), (10), (29), (27) */
    out->eta_core = q.mu * (1.0 / t - 8.0 * q.mu / q.A) -
                    4.0 * q.mu / q.sqrtA * sqrt(1.0 - q.mu / t + 4.0 * q.mu * q.mu / q.A);
    out->xi_core = (1.0 - out->eta_core) * t / (1.0 - out->eta_core * t / q.mu);
    out->nu_core = 0.545 + 0.066 * out->eta_core;
    out->w_core = 2.0 * sqrt(out->xi_core * sa / (q.A * out->nu_core * gf_g12(out->nu_core)));

    /* surface layer, Sec. IV: (31), (33), (32) with Xi-bar_core = Xi_core */
    out->k = sqrt(q.a3 / (2.0 * GF__A2) - 8.0 * t * t / (q.a1 * GF__A2));
    out->ell = GF__LAMBDA0 / out->k;
    out->w_surf = out->w_core * sqrt(out->ell) / gf_bessel_i0(GF__LAMBDA0);
    out->flux_error_surface = GF__A2 / (2.0 * q.a3) / (out->ell * out->ell); /* (35) */

    /* h_min: h - b(h) = ell, i.e. x_b = m ell in (51), i.e.
       theta_0(m h) = theta_1(m ell) + pi (theta_0 > pi/2, so m h > j01 > 2) */
    x_ell = out->m * out->ell;
    gf__theta(1, x_ell, &th, &dth, &mod);
    target = th + GF__PI;
    st = gf__theta_inverse(0, target, 2.0, target + GF__PIO4 + 1.0, target + GF__PIO4, &X);
    if (st != GF_OK) return gf__flow_done(out, GF_ENOCONV);
    out->h_min = X / out->m;

    if (h <= out->h_stop) return gf__flow_done(out, GF_ESTOPS);

    /* basal layer, Sec. VI: (51) as theta_1(x_b) = theta_0(m h) - pi: the
       turning point of w nearest the base; x_b -> 0 (b -> h) as h -> h_stop */
    X = out->m * h;
    gf__theta(0, X, &th, &dth, &mod);
    target = th - GF__PI;
    st = gf__theta_inverse(1, target, 0.0, X, target + 3.0 * GF__PIO4 > 0.0 &&
                           target + 3.0 * GF__PIO4 < X ? target + 3.0 * GF__PIO4 : 0.5 * X, &xb);
    if (st != GF_OK) return gf__flow_done(out, GF_ENOCONV);
    out->b = h - xb / out->m;
    if (h <= out->h_min) return gf__flow_done(out, GF_ESHALLOW);

    /* (49)-(50) without 0/0: w1 = K Y0(X), w2 = -K J0(X), where the
       denominator of (49) equals 2 M0(X) / (pi x_b M1(x_b)) at the root of
       (51) (Wronskian), so K = w_core sqrt(h - b) pi x_b M1(x_b) / (2 M0(X)) */
    gf__basal_init(&bas, X);
    j0X = bas.j0X;
    y0X = bas.y0X;
    gf__theta(1, xb, &th, &dth, &m1b);
    sb = h - out->b;
    K = out->w_core * sqrt(sb) * GF__PI * xb * m1b / (2.0 * sqrt(j0X * j0X + y0X * y0X));
    out->w1 = K * y0X;
    out->w2 = -K * j0X;

    /* velocities: du/ds = -(4/a1) Xi w (20); u = 0 at the base */
    c4 = 4.0 / q.a1;
    out->u_b = c4 * out->xi_b * K / out->m * gf__basal_integral(&bas, xb);
    out->u_ell = out->u_b + c4 * out->xi_core * out->w_core * (2.0 / 3.0) *
                                (sb * sqrt(sb) - out->ell * sqrt(out->ell)); /* (28) */
    out->u_surface = out->u_ell + c4 * t * out->w_surf / out->k * gf__int_i0(GF__LAMBDA0);
    /* h ubar = int_0^h s |du/ds| ds (by parts), each layer in closed form:
       surface int s I0(ks) = s I1(ks)/k; core int s^{3/2} = (2/5) s^{5/2};
       basal int s w = 2 K / (pi m^2) (the (h-b) terms cancel by (51), the
       rest is the Wronskian at m h) */
    out->flow_rate = c4 * (t * out->w_surf * out->ell * gf_bessel_i1(GF__LAMBDA0) / out->k +
                           out->xi_core * out->w_core * 0.4 *
                               (sb * sb * sqrt(sb) - out->ell * out->ell * sqrt(out->ell)) +
                           out->xi_b * 2.0 * K / (GF__PI * out->m * out->m));
    out->ubar = out->flow_rate / h;
    out->ubar_ratio = out->ubar / (h * sqrt(h));
    out->beta = out->ubar / sqrt(h) / (h / out->h_stop);
    out->flux_error_basal = GF__A2 / (2.0 * q.a3) / (sb * sb); /* (35) at z = b */
    return gf__flow_done(out, GF_OK);
}

/* X - x = m h - m (h - z) = m z, formed without cancellation */
static inline double gf__m_offset(const gf_flow *f, double z) { return f->m * z; }

/* volume fraction from (21) with nu-bar = nu_core and stress fraction eta */
static double gf__nu_at(const gf_flow *f, double eta, double s, double w)
{
    double y, nu;
    if (w == 0.0) return GF__NU_C;
    y = f->nu_core * cos(f->alpha) * (1.0 - eta * tan(f->alpha) / f->material.mu_e) * s / (4.0 * w * w);
    if (gf_nu_from_pressure(y, &nu) != GF_OK) return GF__NAN;
    return nu;
}

GFDEF int gf_flow_at(const gf_flow *f, double z, gf_point *out)
{
    double s, t, c4;
    if (!out) return GF_EINVAL;
    out->z = z;
    out->u = out->w = out->nu = out->nu_smooth = out->eta = GF__NAN;
    out->layer = -1;
    if (!f || f->status != GF_OK || !(z >= 0.0 && z <= f->h)) return GF_EINVAL;
    s = f->h - z;
    t = tan(f->alpha);
    c4 = 4.0 / f->material.a1;
    if (z <= f->b) {
        double x = f->m * s, K;
        gf__basal bas;
        out->layer = GF_LAYER_BASAL;
        out->eta = f->eta_b;
        if (z == 0.0) {
            out->w = 0.0;
            out->u = 0.0;
        } else {
            gf__basal_init(&bas, f->m * f->h);
            /* w1 = K Y0(X), w2 = -K J0(X) (see gf_flow_solve) */
            K = fabs(bas.y0X) >= fabs(bas.j0X) ? f->w1 / bas.y0X : -f->w2 / bas.j0X;
            out->w = K * gf__basal_w(&bas, x, gf__m_offset(f, z)); /* (48) */
            if (out->w < 0.0) out->w = 0.0; /* rounding next to the base */
            out->u = c4 * f->xi_b * K / f->m * gf__basal_integral(&bas, x);
        }
    } else if (s >= f->ell) {
        out->layer = GF_LAYER_CORE;
        out->eta = f->eta_core;
        out->w = f->w_core * sqrt(s); /* (27) */
        out->u = f->u_b + c4 * f->xi_core * f->w_core * (2.0 / 3.0) *
                              ((f->h - f->b) * sqrt(f->h - f->b) - s * sqrt(s)); /* (28) */
    } else {
        out->layer = GF_LAYER_SURFACE;
        out->eta = 0.0;
        out->w = f->w_surf * gf_bessel_i0(f->k * s); /* (32) */
        out->u = f->u_ell + c4 * t * f->w_surf / f->k * (gf__int_i0(GF__LAMBDA0) - gf__int_i0(f->k * s));
    }
    out->nu = out->layer == GF_LAYER_CORE ? f->nu_core : gf__nu_at(f, out->eta, s, out->w);
    out->nu_smooth = out->layer == GF_LAYER_CORE ? f->nu_core : gf__nu_at(f, f->eta_core, s, out->w);
    return GF_OK;
}

GFDEF int gf_flow_profile(const gf_flow *f, int n, const double *z, gf_point *out)
{
    int i, st;
    if (n < 0 || (n > 0 && (!z || !out))) return GF_EINVAL;
    for (i = 0; i < n; i++) {
        st = gf_flow_at(f, z[i], &out[i]);
        if (st != GF_OK) return st;
    }
    return GF_OK;
}

GFDEF int gf_flow_mass_average(const gf_flow *f, double *u_mass)
{
    /* int nu u dz / int nu dz by Gauss-Legendre (32 points) per layer; in
       the surface layer s = ell tau^2 removes the sqrt(s) behaviour of nu
       at the free surface */
    double num = 0.0, den = 0.0, lay[3][2];
    int L, i, st;
    if (!u_mass) return GF_EINVAL;
    *u_mass = GF__NAN;
    if (!f || f->status != GF_OK) return GF_EINVAL;
    lay[0][0] = 0.0; lay[0][1] = f->b;
    lay[1][0] = f->b; lay[1][1] = f->h - f->ell;
    lay[2][0] = 0.0; lay[2][1] = 1.0; /* tau */
    for (L = 0; L < 3; L++) {
        double a = lay[L][0], bb = lay[L][1], mid = 0.5 * (a + bb), r = 0.5 * (bb - a);
        for (i = 0; i < 32; i++) {
            double node = mid + r * (i < 16 ? gf__gl32_x[i] : -gf__gl32_x[i - 16]);
            double wgt = r * gf__gl32_w[i < 16 ? i : i - 16], z = node;
            gf_point p;
            if (L == 2) {
                z = f->h - f->ell * node * node;
                wgt *= 2.0 * f->ell * node;
            }
            st = gf_flow_at(f, z, &p);
            if (st != GF_OK) return st;
            num += wgt * p.nu * p.u;
            den += wgt * p.nu;
        }
    }
    *u_mass = num / den;
    return gf__finite(*u_mass) ? GF_OK : GF_EINVAL;
}

#ifdef __cplusplus
}
#endif

#endif /* GRANFLOW_IMPLEMENTATION_DONE */
#endif /* GRANFLOW_IMPLEMENTATION */
