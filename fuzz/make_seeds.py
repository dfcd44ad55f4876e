#!/usr/bin/python3
"""Writes the seed corpora fuzz/corpus/<harness>/seed-* (run from anywhere:
/usr/bin/python3 fuzz/make_seeds.py).  Each seed is encoded exactly as the
harness decodes its input (fuzz/fuzz_*.c, fuzz/fuzz_model.h): 8 bytes per
double (little-endian IEEE 754, any bit pattern), 4 per int, 1 per selector
byte.  Only files named seed-* are written; corpus files added by
`make fuzz-merge` are left alone.  Needs only the standard library."""
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")
DEG = math.pi / 180.0
PAPER_AMIN = 20.7 * DEG
PAPER_AMAX = 32.8 * DEG
PAPER_A1 = 1.1390305137971455
INT_MAX = 2**31 - 1
INT_MIN = -2**31


def d(x):
    """a double, 8 bytes"""
    return struct.pack("<d", x)


def bits(u):
    """a double from its bit pattern (NaN payloads, signalling NaNs)"""
    return struct.pack("<Q", u)


def i32(v):
    return struct.pack("<i", v)


def u8(v):
    return bytes([v & 0xFF])


def frac(f):
    """fz_frac: 53 bits of the 64-bit word, f in [0, 1]"""
    v = int(round(f * 9007199254740991.0)) << 11
    return struct.pack("<Q", v)


def small(k):
    """fz_small: a step count -8..7 as the low nibble of a byte"""
    assert -8 <= k <= 7
    return (k + 8) & 15


# fz_specials in fuzz_common.h (index -> value)
SPECIALS = ["0", "-0", "tmin", "-tmin", "dblmin", "below_dblmin", "1e-300", "1e-8", "0.5", "1", "-1",
            "pi/2 down", "pi/2 up", "pi", "10", "1e6", "1e300", "dblmax", "-dblmax", "inf", "-inf", "nan", "-nan"]


def sp(name):
    return SPECIALS.index(name)


# ---------------------------------------------------------------- bessel

def bessel_rec(x, s=1, flags=0x0F, raw=None):
    return (raw if raw is not None else d(x)) + i32(s) + u8(flags)


def bessel_seeds():
    tmin = 4.9406564584124654e-324
    xs = {
        "zero": 0.0, "minus-zero": -0.0, "one": 1.0, "minus-one": -1.0, "half": 0.5,
        "j0-first-zero": 2.404825557695773, "j1-first-zero": 3.8317059702075125,
        "y0-first-zero": 0.8935769662791675, "y1-first-zero": 2.197141326031017,
        "piece-2": 2.0, "piece-32": 32.0, "piece-below-32": math.nextafter(32.0, 0), "large-phase-2p22": 4194304.0,
        "x-1e4": 1e4, "x-1e6": 1e6, "x-1e300": 1e300, "dblmax": sys.float_info.max, "-dblmax": -sys.float_info.max,
        "i-overflow-713.98": 713.98, "i-overflow-713.99": 713.99, "i0-threshold-713.9869": 713.9869,
        "i1-threshold-713.9876": 713.9876, "x-700": 700.0, "-x-700": -700.0,
        "y1-overflow-edge": 2.0 / (math.pi * sys.float_info.max), "subnormal-min": tmin, "-subnormal-min": -tmin,
        "dblmin": sys.float_info.min, "x-1e-300": 1e-300, "x-1e-8": 1e-8, "inf": math.inf, "-inf": -math.inf,
        "negative-3": -3.0,
    }
    seeds = {}
    for name, x in xs.items():
        seeds[name] = bessel_rec(x, 1, 0x0F)
    seeds["nan"] = bessel_rec(0, 1, 0x0F, raw=bits(0x7FF8000000000000))
    seeds["nan-payload"] = bessel_rec(0, 2, 0x05, raw=bits(0x7FF8000000000123))
    seeds["snan"] = bessel_rec(0, 3, 0x0A, raw=bits(0x7FF0000000000001))
    seeds["-nan"] = bessel_rec(0, 1, 0x0F, raw=bits(0xFFF8000000000000))
    seeds["jy01-no-outputs"] = bessel_rec(5.0, 1, 0x00)
    seeds["jy01-masks"] = b"".join(bessel_rec(2.5, 1, m) for m in range(16))
    seeds["zeros-large-s"] = bessel_rec(1.0, 1000000, 0x0F) + bessel_rec(1.0, INT_MAX, 0x0F)
    seeds["zeros-bad-s"] = bessel_rec(1.0, 0, 0x0F) + bessel_rec(1.0, -1, 0x0F) + bessel_rec(1.0, INT_MIN, 0x0F)
    seeds["zeros-accurate-range"] = bessel_rec(1.0, 3999, 0x1F) + bessel_rec(1.0, 1, 0x1F)
    seeds["specials-all"] = b"".join(bessel_rec(0, 1, 0x80 | (k << 4) | m, raw=d(0)) for k in range(8) for m in (0x0F, 0x4F))
    seeds["strerror-codes"] = b"".join(bessel_rec(1.0, s, 0x0F) for s in (-1, 0, 1, 2, 3, 4, 5, 6, 100))
    seeds["pressure-nu"] = b"".join(bessel_rec(x, 1, 0x0F) for x in (0.49, math.nextafter(0.49, 1), 0.63999999, 0.64, 0.3, 1e10))
    return seeds


# ---------------------------------------------------------------- roots

K_POLY, K_POLY_NAN, K_POLY_INF, K_STEP, K_POW, K_POLE, K_SIN, K_EXP, K_NAN_AFTER = range(9)


def coef(x):
    """read_coef mode 0: a raw double"""
    return u8(0) + d(x)


def coef_special(name):
    return u8(3 | (sp(name) << 2))


def fn(kind, coefs, t=0.0, k=0.5, dmode=0, dconst=1.0, n_nan=5, extra=None):
    deg = len(coefs) - 1
    # the byte k with k % K_COUNT == kind and (k >> 4) % 6 == deg (read_fn)
    k_byte = next(k for k in range(256) if k % 9 == kind and (k >> 4) % 6 == deg)
    out = u8(k_byte) + u8(dmode) + b"".join(coef(c) for c in coefs)
    if kind in (K_STEP, K_SIN, K_EXP):
        out += b"".join(coef(c) for c in (extra or (-1.0, 1.0)))
    return out + coef(t) + frac(k / 8.0) + coef(dconst) + u8(n_nan)


def end(x):
    """read_end mode 0: a raw double"""
    return u8(0) + d(x)


def end_special(name):
    return u8(3 | (sp(name) << 2))


def tol(x):
    if x == 0:
        return u8(0)
    return u8(2) + d(x)


def tol_special(name):
    return u8(3 | (sp(name) << 2))


def iters(v):
    if v == INT_MAX:
        return u8(5) + i32(0)
    if v == INT_MIN:
        return u8(6 | 8) + i32(0)
    if v == 0:
        return u8(6) + i32(0)
    return u8(2) + i32(v)  # v % 10001


def quad(n=8, panels=4, raw_n=None, panel_mode=0):
    orders = {4: 0, 8: 1, 16: 2, 32: 3, 0: 6, 3: 7}
    if raw_n is not None:
        q = 8 | (panel_mode << 4)
        return u8(q) + i32(raw_n) + i32(panels)
    q = orders[n] | (panel_mode << 4)
    return u8(q) + i32(0) + i32(panels - 1 if panel_mode < 2 else panels)


def roots_case(f, a, b, at, rt, mi, x0=None, q=None):
    out = f + a + b + at + rt + mi
    if x0 is None:
        out += u8(0) + frac(0.6)
    else:
        out += u8(1) + x0
    return out + (q if q is not None else quad())


def roots_seeds():
    s = {}
    s["linear-root-quarter"] = roots_case(fn(K_POLY, [-0.25, 1.0]), end(0.0), end(1.0), tol(0), tol(0), iters(100))
    s["cubic-triple-root"] = roots_case(fn(K_POLY, [0, 0, 0, 1.0]), end(-1.0), end(2.0), tol(1e-10), tol(0), iters(1000))
    s["quintic-all-coefs"] = roots_case(fn(K_POLY, [-1, 2, -3, 0.5, 1, 0.25]), end(-3.0), end(3.0), tol(0), tol(1e-12),
                                        iters(10000), q=quad(32, 7))
    s["step-jump"] = roots_case(fn(K_STEP, [0], t=0.3, extra=(-1.0, 1.0)), end(0.0), end(1.0), tol(0), tol(0), iters(200))
    s["nan-beyond-0.7"] = roots_case(fn(K_POLY_NAN, [-0.5, 1.0], t=0.7), end(0.0), end(1.0), tol(0), tol(0), iters(100))
    s["inf-beyond-0.7"] = roots_case(fn(K_POLY_INF, [-0.5, 1.0], t=0.7), end(-1.0), end(1.0), tol(0), tol(0), iters(100))
    s["pole"] = roots_case(fn(K_POLE, [0], t=0.3), end(0.0), end(1.0), tol(0), tol(0), iters(10000))
    s["flat-root-pow8"] = roots_case(fn(K_POW, [0], t=0.123, k=7.9), end(-1.0), end(1.0), tol(0), tol(0), iters(10000))
    s["steep-root-pow0.01"] = roots_case(fn(K_POW, [0], t=0.5, k=0.01), end(0.0), end(1.0), tol(0), tol(0), iters(10000))
    s["sin-many-roots"] = roots_case(fn(K_SIN, [0], extra=(50.0, 0.1)), end(-10.0), end(10.0), tol(0), tol(0), iters(1000))
    s["exp-overflow"] = roots_case(fn(K_EXP, [0], extra=(800.0, 2.0)), end(-1.0), end(1.0), tol(0), tol(0), iters(1000))
    s["nan-after-5-calls"] = roots_case(fn(K_NAN_AFTER, [-0.25, 1.0], n_nan=5), end(0.0), end(1.0), tol(0), tol(0), iters(100))
    s["int-max-iter"] = roots_case(fn(K_POLY, [-1e-300, 1.0]), end(-1e300), end(1e300), tol(0), tol(0), iters(INT_MAX))
    s["int-min-iter"] = roots_case(fn(K_POLY, [-0.25, 1.0]), end(0.0), end(1.0), tol(0), tol(0), iters(INT_MIN))
    s["zero-iter"] = roots_case(fn(K_POLY, [-0.25, 1.0]), end(0.0), end(1.0), tol(0), tol(0), iters(0))
    s["one-iter"] = roots_case(fn(K_POLY, [-0.25, 1.0]), end(0.0), end(1.0), tol(0), tol(0), iters(1))
    s["nan-end"] = roots_case(fn(K_POLY, [-0.25, 1.0]), end_special("nan"), end(1.0), tol(0), tol(0), iters(100))
    s["inf-end"] = roots_case(fn(K_POLY, [-0.25, 1.0]), end(0.0), end_special("inf"), tol(0), tol(0), iters(100))
    s["nan-tol"] = roots_case(fn(K_POLY, [-0.25, 1.0]), end(0.0), end(1.0), tol_special("nan"), tol(0), iters(100))
    s["negative-tol"] = roots_case(fn(K_POLY, [-0.25, 1.0]), end(0.0), end(1.0), tol(-1.0), tol(0), iters(100))
    s["huge-tol"] = roots_case(fn(K_POLY, [-0.25, 1.0]), end(0.0), end(1.0), tol(1e308), tol(1e308), iters(100))
    s["no-sign-change"] = roots_case(fn(K_POLY, [1.0, 0, 1.0]), end(-1.0), end(1.0), tol(0), tol(0), iters(100))
    s["root-at-end"] = roots_case(fn(K_POLY, [0, 1.0]), end(0.0), end(1.0), tol(0), tol(0), iters(100))
    s["reversed-bracket"] = roots_case(fn(K_POLY, [-0.25, 1.0]), end(1.0), end(0.0), tol(0), tol(0), iters(100))
    s["subnormal-bracket"] = roots_case(fn(K_POLY, [-1e-322, 1.0]), end(0.0), end(1e-321), tol(0), tol(0), iters(10000))
    s["newton-nan-derivative"] = roots_case(fn(K_POLY, [-2.0, 0, 1.0], dmode=1), end(0.0), end(2.0), tol(0), tol(0),
                                            iters(1000), x0=end(1.0))
    s["newton-zero-derivative"] = roots_case(fn(K_POLY, [-2.0, 0, 1.0], dmode=3), end(0.0), end(2.0), tol(0), tol(0),
                                             iters(1000), x0=end(1.0))
    s["newton-wrong-sign"] = roots_case(fn(K_POLY, [-2.0, 0, 1.0], dmode=5), end(0.0), end(2.0), tol(0), tol(0),
                                        iters(1000), x0=end(1.9))
    s["newton-x0-outside"] = roots_case(fn(K_POLY, [-2.0, 0, 1.0]), end(0.0), end(2.0), tol(0), tol(0), iters(1000),
                                        x0=end(5.0))
    s["quad-orders"] = roots_case(fn(K_POLY, [1, 1, 1, 1, 1, 1]), end(-1.0), end(1.0), tol(0), tol(0), iters(10),
                                  q=quad(16, 64))
    s["quad-order-3"] = roots_case(fn(K_POLY, [1.0]), end(0.0), end(1.0), tol(0), tol(0), iters(10), q=quad(3, 1))
    s["quad-order-int-max"] = roots_case(fn(K_POLY, [1.0]), end(0.0), end(1.0), tol(0), tol(0), iters(10),
                                         q=quad(raw_n=INT_MAX, panels=1))
    s["quad-panels-over-max"] = roots_case(fn(K_POLY, [1.0]), end(0.0), end(1.0), tol(0), tol(0), iters(10),
                                           q=u8(0 | (3 << 4) | 64) + i32(0) + i32(5))
    s["quad-panels-negative"] = roots_case(fn(K_POLY, [1.0]), end(0.0), end(1.0), tol(0), tol(0), iters(10),
                                           q=u8(0 | (3 << 4)) + i32(0) + i32(7))
    s["quad-panels-int-min"] = roots_case(fn(K_POLY, [1.0]), end(0.0), end(1.0), tol(0), tol(0), iters(10),
                                          q=u8(8 | (2 << 4)) + i32(4) + i32(INT_MIN))
    s["quad-huge-interval"] = roots_case(fn(K_POLY, [1.0]), end(-1e308), end(1e308), tol(0), tol(0), iters(10),
                                         q=quad(8, 3))
    return s


# ---------------------------------------------------------------- model inputs (fuzz_model.h)

def a1_theory():
    return u8(0)


def a1_raw(x):
    return u8(1) + d(x)


def mat_raw(mu, e, a1):
    return u8(0) + d(mu) + d(e) + d(a1)


def mat_limits(amin, amax, a1=None):
    return u8(1) + d(amin) + d(amax) + (a1_theory() if a1 is None else a1_raw(a1))


def mat_paper(kmin=0, kmax=0):
    return u8(3) + u8(small(kmin) | (small(kmax) << 4))


def mat_edge(e, k=0):
    """mode 7: 2 mu_E = sqrt(a1 a3) moved by k ulps (known defect: skipped)"""
    return u8(7) + u8(small(k)) + frac(e) + a1_theory()


def mat_special(mu_name, e_name=None, a1_name=None, mu=None, e=0.5):
    sel = 5 | (8 if mu_name else 0) | (16 if e_name else 0) | (32 if a1_name else 0)
    out = u8(sel)
    out += u8(sp(mu_name)) if mu_name else d(mu)
    out += u8(sp(e_name)) if e_name else frac(e)
    if a1_name:
        out += u8(sp(a1_name))
    return out


def mat_close_angles(f, ulps):
    """mode 4, case 0: alpha_max = alpha_min + ulps ulps"""
    return u8(4) + u8(0 | ((ulps - 1) << 2)) + frac(f) + a1_theory()


def alpha_raw(x):
    return u8(0) + u8(small(0)) + d(x)


def alpha_at(which, k=0):
    """which: 1 alpha_min, 2 alpha_max, 3 alpha'_max, +- k ulps"""
    return u8(which) + u8(small(k))


def alpha_inside(f, near_max=False, pow8=False):
    return u8(4 | (8 if pow8 else 0) | (16 if near_max else 0)) + u8(small(0)) + frac(f)


def alpha_special(name):
    return u8(6) + u8(small(0)) + u8(sp(name))


def depth_raw(h):
    return u8(0) + u8(small(0)) + d(h)


def depth_at(which, k=0):
    """which: 1 h_stop, 2 h_min, +- k ulps"""
    return u8(which) + u8(small(k))


def depth_hmax(k=0):
    return u8(6 | 8) + u8(small(k))


def depth_special(name):
    return u8(5) + u8(small(0)) + u8(sp(name))


# ---------------------------------------------------------------- flow

def base(d_b=1.0, delta=None, e_w=0.5):
    """check_agitated, fractions: d_b = 2 f, delta = d_b (sel & 4) or 2 f"""
    sel = 0 if delta is not None else 4
    out = u8(sel) + frac(d_b / 2.0)
    if delta is not None:
        out += frac(delta / 2.0)
    return out + frac(e_w)


def base_raw(d_b, delta, e_w):
    return u8(1) + d(d_b) + d(delta) + d(e_w)


def height(kind, k=0, x=None):
    """kind: 0 raw, 1 fraction of h, 2 b, 3 h - ell, 4 h, 5 zero (+- k ulps), 6 special, 7 core"""
    out = u8(kind) + u8(small(k))
    if kind == 0:
        out += d(x)
    elif kind in (1, 7):
        out += frac(x if x is not None else 0.5)
    elif kind == 6:
        out += u8(sp(x))
    return out


def profile(heights):
    n = len(heights)
    assert 1 <= n <= 8
    return u8(n - 1) + b"".join(heights)


def units(d_m=1e-3):
    """fractions: d = 10^(-6 + 6 f); g = 9.81, rho_s = 2500"""
    f = (math.log10(d_m) + 6.0) / 6.0
    return u8(0) + frac(f)


def units_raw(dd, g, rho):
    return u8(1) + d(dd) + d(g) + d(rho)


def std_heights():
    return height(1, 0, 0.5) + height(2, 0) + height(3, 0)


def flow_case(mat, alpha, depth, bs=None, hs=None, prof=None, un=None, altered=b""):
    return (mat + alpha + (bs or base()) + depth + (hs or std_heights()) +
            (prof or profile([height(5), height(4), height(2, 1), height(3, -1)])) + (un or units()) + altered)


def flow_seeds():
    s = {}
    P = mat_paper()
    s["paper-alpha25-h20"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0))
    s["paper-raw-angles"] = flow_case(mat_limits(PAPER_AMIN, PAPER_AMAX), alpha_raw(25 * DEG), depth_raw(30.0))
    s["paper-raw-params"] = flow_case(mat_raw(0.4175187843103806, 0.5691412746358846, PAPER_A1), alpha_raw(0.45),
                                      depth_raw(30.0))
    for which, name in ((1, "alpha_min"), (2, "alpha_max"), (3, "alpha_max_basal")):
        for k in (-1, 0, 1):
            s["paper-%s%+d" % (name, k)] = flow_case(P, alpha_at(which, k), depth_raw(50.0))
    for which, name in ((1, "h_stop"), (2, "h_min")):
        for k in (-1, 0, 1):
            s["paper-alpha25-%s%+d" % (name, k)] = flow_case(P, alpha_raw(25 * DEG), depth_at(which, k))
    s["paper-near-alpha_max"] = flow_case(P, alpha_inside(1e-3, near_max=True, pow8=True), depth_raw(100.0))
    s["paper-near-alpha_min"] = flow_case(P, alpha_inside(0.1, pow8=True), depth_at(2, 1))
    s["paper-angles-ulps"] = flow_case(mat_paper(-3, 5), alpha_raw(25 * DEG), depth_raw(20.0))
    s["paper-h-max"] = flow_case(P, alpha_raw(25 * DEG), depth_hmax(0))
    s["paper-h-above-max"] = flow_case(P, alpha_raw(25 * DEG), depth_hmax(1))
    s["paper-deep"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(1e9))
    s["paper-shallow"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(1e-3))
    s["alpha-pi-over-2"] = flow_case(P, alpha_special("pi/2 down"), depth_raw(20.0))
    s["alpha-nan"] = flow_case(P, alpha_special("nan"), depth_raw(20.0))
    s["alpha-zero"] = flow_case(P, alpha_special("0"), depth_raw(20.0))
    s["h-nan"] = flow_case(P, alpha_raw(25 * DEG), depth_special("nan"))
    s["h-inf"] = flow_case(P, alpha_raw(25 * DEG), depth_special("inf"))
    s["h-subnormal"] = flow_case(P, alpha_raw(25 * DEG), depth_special("tmin"))
    s["mu-subnormal"] = flow_case(mat_special("tmin"), alpha_raw(0.5), depth_raw(20.0))
    s["mu-nan"] = flow_case(mat_special("nan"), alpha_raw(0.5), depth_raw(20.0))
    s["e-one"] = flow_case(mat_special(None, "1", mu=0.4), alpha_raw(0.5), depth_raw(20.0))
    s["a1-inf"] = flow_case(mat_special(None, None, "inf", mu=0.4), alpha_raw(0.5), depth_raw(20.0))
    s["validity-edge"] = flow_case(mat_edge(0.5, -2), alpha_raw(0.6), depth_raw(20.0))
    s["close-angles"] = flow_case(mat_close_angles(0.3, 4), alpha_at(1, 1), depth_raw(1e6))
    s["steep-material"] = flow_case(mat_limits(60 * DEG, 89 * DEG), alpha_raw(75 * DEG), depth_raw(20.0))
    s["gentle-material"] = flow_case(mat_limits(1 * DEG, 5 * DEG, 2.0), alpha_raw(3 * DEG), depth_raw(20.0))
    s["heights-edges"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0),
                                   hs=height(2, -1) + height(3, 1) + height(4, 1),
                                   prof=profile([height(6, 0, "nan"), height(0, 0, -1e-30), height(6, 0, "inf")]))
    s["profile-negative-n"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0), prof=u8(0x80 | 2))
    s["profile-int-min"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0), prof=u8(0xC0))
    s["agitated-paper-base"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0), bs=base(1.0, None, 0.5))
    s["agitated-bad-base"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0), bs=base_raw(-1.0, 0.5, 1.0))
    s["agitated-ew-zero"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0), bs=base_raw(0.5, 0.0, 0.0))
    s["units-bad"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0), un=units_raw(-1.0, 9.81, 2500.0))
    s["units-huge"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0), un=units_raw(1e300, 1e300, 1e300))
    s["units-subnormal"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0), un=units_raw(5e-324, 9.81, 2500.0))
    # a solved flow with one field altered (field index, value)
    for idx, name, v in ((4, "h", 50.0), (15, "b", -1.0), (5, "eta_core", math.nan), (24, "w_core", math.inf),
                         (9, "ell", 0.0), (0, "mu_e", 1e300)):
        s["altered-%s" % name] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0),
                                           altered=u8(idx) + d(v) + height(1, 0, 0.3))
    s["altered-status"] = flow_case(P, alpha_raw(25 * DEG), depth_raw(20.0), altered=u8(40) + d(0) + i32(7) + height(4))
    return s


# ---------------------------------------------------------------- inverse

def ubar_raw(x):
    return u8(0) + d(x)


def ubar_frac(f):
    return u8(2) + frac(f)


def ubar_of_flow(k=0):
    return u8(3) + u8(small(k))


def fit_points(points, a1=None, n=None, noise=False, nullrms=False):
    """raw points (sel & 2), n = len(points) unless given; at most 80"""
    sel = 2 | (1 if a1 is not None else 0) | (16 if noise else 0) | (32 if nullrms else 0)
    nn = len(points) if n is None else n
    nb = nn if nn >= 0 else (0x80 | (-nn & 3))
    out = u8(sel) + u8(nb)
    if a1 is not None:
        out += a1_raw(a1)
    for a, h in points:
        out += d(a) + d(h)
    return out


def fit_from_material(n, noise=True, a1=None):
    """h_stop of the material at angles in (alpha_min, alpha'_max] (the first 16)"""
    sel = (1 if a1 is not None else 0) | (16 if noise else 0)
    out = u8(sel) + u8(n)
    if a1 is not None:
        out += a1_raw(a1)
    for i in range(16):
        out += frac((i + 0.5) / 16.0)
        if noise:
            out += frac(0.5 + 0.3 * math.sin(i))
    return out


def inverse_case(mat, which, alpha, depth, rest=b""):
    return mat + u8(which) + alpha + depth + rest


def inverse_seeds():
    s = {}
    P = mat_paper()
    fr = lambda u: ubar_raw(u) + frac(0.5) + u8(1)  # noqa: E731  friction: ubar, then a larger one
    s["friction-paper-h20-ubar10"] = inverse_case(P, 1, alpha_raw(25 * DEG), depth_raw(20.0), fr(10.0))
    s["friction-ubar0"] = inverse_case(P, 1, alpha_raw(25 * DEG), depth_raw(20.0), fr(0.0))
    s["friction-thin"] = inverse_case(P, 1, alpha_raw(25 * DEG), depth_raw(0.5), fr(1.0))
    s["friction-extension"] = inverse_case(P, 1, alpha_raw(25 * DEG), depth_at(2, -1), ubar_of_flow(0) + frac(0.1) + u8(0))
    s["friction-saturation"] = inverse_case(P, 1, alpha_raw(25 * DEG), depth_raw(20.0), fr(1e6))
    s["friction-h-max"] = inverse_case(P, 1, alpha_raw(25 * DEG), depth_hmax(0), fr(10.0))
    s["friction-bad-ubar"] = inverse_case(P, 1, alpha_raw(25 * DEG), depth_raw(20.0), u8(1) + u8(sp("-1")))
    s["alpha-of-flow-paper"] = inverse_case(P, 2, alpha_raw(25 * DEG), depth_raw(20.0), ubar_of_flow(0))
    s["alpha-of-flow-near-h_min"] = inverse_case(P, 2, alpha_raw(28 * DEG), depth_at(2, 1), ubar_of_flow(0))
    s["alpha-of-flow-near-alpha_max"] = inverse_case(P, 2, alpha_inside(1e-2, near_max=True, pow8=True),
                                                     depth_raw(40.0), ubar_of_flow(0))
    s["depth-from-velocity-paper"] = inverse_case(P, 4, alpha_raw(25 * DEG), depth_raw(20.0))
    s["depth-from-rate-paper"] = inverse_case(P, 8, alpha_raw(25 * DEG), depth_raw(20.0))
    s["depth-both-near-h_min"] = inverse_case(P, 12, alpha_raw(30 * DEG), depth_at(2, 2))
    s["depth-alpha_min+1"] = inverse_case(P, 12, alpha_at(1, 1), depth_raw(100.0))
    s["depth-alpha_max-1"] = inverse_case(P, 12, alpha_at(2, -1), depth_raw(100.0))
    s["depth-raw-targets"] = inverse_case(P, 4 | 8 | 16 | 32, alpha_raw(25 * DEG), depth_raw(20.0), d(1e300) + d(-1.0))
    s["depth-deep"] = inverse_case(P, 12, alpha_raw(25 * DEG), depth_raw(1e11))
    s["all-paper"] = inverse_case(P, 15, alpha_raw(27 * DEG), depth_raw(35.0), fr(5.0) + ubar_of_flow(0))
    s["fit-paper-16-noisy"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0), fit_from_material(16))
    s["fit-paper-exact"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0), fit_from_material(8, noise=False))
    s["fit-n-64"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0), fit_from_material(64))
    s["fit-n-65"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0), fit_from_material(65))
    s["fit-n-80"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0), fit_from_material(80))
    s["fit-n-1"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0), fit_from_material(1))
    s["fit-n-negative"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0), fit_points([(0.4, 10.0)] * 2, n=-2))
    s["fit-raw-points"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0),
                                       fit_points([(21 * DEG, 100.0), (22 * DEG, 30.0), (25 * DEG, 10.0), (28 * DEG, 5.0)]))
    s["fit-bad-point"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0),
                                      fit_points([(21 * DEG, 100.0), (math.nan, 30.0), (25 * DEG, 10.0)]))
    s["fit-bad-a1"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0),
                                   fit_points([(21 * DEG, 100.0), (25 * DEG, 10.0)], a1=-1.0))
    s["fit-null-rms"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0),
                                     fit_points([(21 * DEG, 100.0), (25 * DEG, 10.0), (28 * DEG, 5.0)], nullrms=True))
    s["fit-same-angle"] = inverse_case(P, 64, alpha_raw(25 * DEG), depth_raw(20.0),
                                       fit_points([(0.5, 0.5), (0.5, 0.7), (0.5, 0.6)]))
    s["invalid-material"] = inverse_case(mat_special("nan"), 15 | 64, alpha_raw(0.5), depth_raw(20.0),
                                         fr(1.0) + ubar_raw(1.0) + fit_points([(0.4, 10.0), (0.5, 5.0)]))
    s["steep-material-all"] = inverse_case(mat_limits(50 * DEG, 80 * DEG), 15, alpha_raw(70 * DEG), depth_raw(20.0),
                                           fr(3.0) + ubar_of_flow(0))
    return s


# ---------------------------------------------------------------- cli

def cli(*args, data=None):
    out = b"\0".join(a.encode() for a in args)
    if data is not None:
        out += b"\0\0\0" + data.encode()
    return out


def cli_seeds():
    mat = ["--alpha-min", "20.7", "--alpha-max", "32.8"]
    s = {}
    s["help"] = cli("--help")
    s["help-solve"] = cli("help", "solve")
    s["version"] = cli("--version")
    s["no-command"] = b""
    s["unknown-command"] = cli("frobnicate")
    s["limits-paper"] = cli("limits", *mat)
    s["limits-json"] = cli("limits", *mat, "--json")
    s["limits-mu-e"] = cli("limits", "--mu-e", "0.4175", "--e-eff", "0.569", "--a1", "theory", "--csv")
    s["hstop-single"] = cli("hstop", *mat, "--alpha", "25")
    s["hstop-range"] = cli("hstop", *mat, "--alpha-from", "20", "--alpha-to", "34", "--alpha-step", "0.5")
    s["hstop-range-json"] = cli("hstop", *mat, "--alpha-from=21", "--alpha-to=32", "--json")
    s["hstop-below-min"] = cli("hstop", *mat, "--alpha", "20")
    s["hstop-above-basal"] = cli("hstop", *mat, "--alpha", "40", "--json")
    s["solve-paper"] = cli("solve", *mat, "--alpha", "25", "--h", "20")
    s["solve-json"] = cli("solve", *mat, "--alpha", "25", "--h", "20", "--json")
    s["solve-csv"] = cli("solve", *mat, "--alpha", "25", "--h", "20", "--csv")
    s["solve-stops"] = cli("solve", *mat, "--alpha", "25", "--h", "1", "--json")
    s["solve-shallow"] = cli("solve", *mat, "--alpha", "30", "--h", "3.5")
    s["solve-accel"] = cli("solve", *mat, "--alpha", "33", "--h", "20", "--json")
    s["solve-deep"] = cli("solve", *mat, "--alpha", "25", "--h", "1e12")
    s["profile-paper"] = cli("profile", *mat, "--alpha", "25", "--h", "20", "--n", "5")
    s["profile-csv"] = cli("profile", "--mu-e", "0.4", "--e-eff", "0.5", "--alpha", "25", "--h", "20", "--n", "3",
                           "--csv")
    s["profile-json"] = cli("profile", *mat, "--alpha=25", "--h=20", "--n=2", "--json")
    s["profile-bad-n"] = cli("profile", *mat, "--alpha", "25", "--h", "20", "--n", "1")
    s["friction-paper"] = cli("friction", *mat, "--h", "20", "--ubar", "10")
    s["friction-json"] = cli("friction", *mat, "--h", "20", "--ubar", "0", "--json")
    s["friction-extension"] = cli("friction", *mat, "--h", "2", "--ubar", "1000", "--csv")
    s["fit-stdin"] = cli("fit", "--data", "-", data="21 100\n22 30\n25 10\n28 5\n")
    s["fit-file-json"] = cli("fit", "--data", "points.txt", "--json", data="# alpha h\n21, 100\n25\t10\n\n28 5 # c\n")
    s["fit-missing-file"] = cli("fit", "--data=missing")
    s["fit-bad-line"] = cli("fit", "--data=-", data="21 100\nabc\n")
    s["fit-one-point"] = cli("fit", "--data", "-", "--a1", "1.2", data="21 100\n")
    s["fit-long-line"] = cli("fit", "--data", "-", data="21 " + "1" * 600 + "\n")
    s["fit-65-points"] = cli("fit", "--data", "-", data="".join("%g %g\n" % (21 + 0.1 * i, 50.0 / (1 + i)) for i in range(65)))
    s["error-nan-value"] = cli("solve", *mat, "--alpha", "nan", "--h", "20")
    s["error-twice"] = cli("solve", *mat, *mat, "--alpha", "25", "--h", "20")
    s["error-both-materials"] = cli("limits", *mat, "--mu-e", "0.4", "--e-eff", "0.5")
    s["error-csv-json"] = cli("limits", *mat, "--csv", "--json")
    s["error-missing-value"] = cli("solve", *mat, "--alpha")
    s["error-flag-value"] = cli("limits", *mat, "--csv=1")
    s["error-long-option"] = cli("limits", "--" + "x" * 80)
    s["error-angle-range"] = cli("limits", "--alpha-min", "-5", "--alpha-max", "95")
    s["error-huge-number"] = cli("solve", *mat, "--alpha", "25", "--h", "1e999")
    return s


def write(harness, seeds):
    d_ = os.path.join(CORPUS, harness)
    os.makedirs(d_, exist_ok=True)
    for name, data in seeds.items():
        with open(os.path.join(d_, "seed-" + name), "wb") as f:
            f.write(data)
    return len(seeds)


def main():
    total = 0
    for h, fn_ in (("fuzz_bessel", bessel_seeds), ("fuzz_roots", roots_seeds), ("fuzz_flow", flow_seeds),
                   ("fuzz_inverse", inverse_seeds), ("fuzz_cli", cli_seeds)):
        n = write(h, fn_())
        print("%-13s %3d seeds" % (h, n))
        total += n
    print("wrote %d seeds under %s" % (total, CORPUS))


if __name__ == "__main__":
    main()
