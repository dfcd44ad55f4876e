/* Helpers shared by the fuzz harnesses (fuzz/fuzz_*.c).
 *
 * Input decoding: a harness reads its arguments from the fuzzer's bytes in
 * order, 8 bytes per double (memcpy, so every bit pattern occurs: NaN
 * payloads, subnormals, infinities, -0), 4 per int, 1 per selector byte;
 * past the end of the input every read gives zero bytes, so every input is
 * valid and short inputs mean "zeros".
 *
 * Failures: fz_fail() prints the broken clause and the harness's context to
 * stderr and calls abort() (libFuzzer then saves the input as a crash).  In
 * the replay build (FZ_REPLAY, fuzz/replay.c) it records the failure and
 * returns instead, so one bad corpus file fails one check and the replay
 * goes on.
 *
 * The harness file defines GRANFLOW_IMPLEMENTATION and includes granflow.h
 * and tests/contract.h before this file. */
#ifndef FZ_COMMON_H
#define FZ_COMMON_H

#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const uint8_t *p;
    size_t n;
} fz_in;

static void fz_take(fz_in *in, void *dst, size_t k)
{
    size_t m = in->n < k ? in->n : k;
    memset(dst, 0, k);
    if (m) memcpy(dst, in->p, m);
    in->p += m;
    in->n -= m;
}

static uint8_t fz_u8(fz_in *in)
{
    uint8_t v;
    fz_take(in, &v, 1);
    return v;
}

static int fz_int(fz_in *in)
{
    int32_t v;
    fz_take(in, &v, 4);
    return (int)v;
}

static double fz_raw(fz_in *in)
{
    double v;
    fz_take(in, &v, 8);
    return v;
}

/* a fraction in [0, 1] from 8 bytes (53 bits) */
static double fz_frac(fz_in *in)
{
    uint64_t v;
    fz_take(in, &v, 8);
    return (double)(v >> 11) * (1.0 / 9007199254740991.0);
}

/* x moved by k floating-point steps (k < 0: down) */
static double fz_ulps(double x, int k)
{
    while (k > 0) { x = nextafter(x, HUGE_VAL); k--; }
    while (k < 0) { x = nextafter(x, -HUGE_VAL); k++; }
    return x;
}

/* a small signed step count -8..7 from a byte */
static int fz_small(uint8_t b) { return (int)(b & 15u) - 8; }

/* the extended reals the contract is about */
static const double fz_specials[] = {
    0.0, -0.0, 4.9406564584124654e-324, -4.9406564584124654e-324, 2.2250738585072014e-308,
    2.2250738585072009e-308, 1e-300, 1e-8, 0.5, 1.0, -1.0, 1.5707963267948966, 1.5707963267948968,
    3.141592653589793, 10.0, 1e6, 1e300, 1.7976931348623157e308, -1.7976931348623157e308,
    HUGE_VAL, -HUGE_VAL, NAN, -NAN};
#define FZ_NSPECIALS ((int)(sizeof fz_specials / sizeof fz_specials[0]))

static double fz_special(uint8_t b) { return fz_specials[b % FZ_NSPECIALS]; }

/* ------------------------------------------------------------------------ */
/* failure reporting                                                         */
/* ------------------------------------------------------------------------ */

/* what the harness is doing, printed with a failure: a printf format with
   up to six doubles (kept unformatted until a failure, for speed) */
static const char *fz_cfmt = "";
static double fz_cv[6];

static void fz_ctx(const char *fmt, double a, double b, double c, double d, double e, double f)
{
    fz_cfmt = fmt;
    fz_cv[0] = a; fz_cv[1] = b; fz_cv[2] = c; fz_cv[3] = d; fz_cv[4] = e; fz_cv[5] = f;
}

static const char *fz_ctx_str(void)
{
    static char buf[768];
    snprintf(buf, sizeof buf, fz_cfmt, fz_cv[0], fz_cv[1], fz_cv[2], fz_cv[3], fz_cv[4], fz_cv[5]);
    return buf;
}

#ifdef FZ_TRACE
/* -DFZ_TRACE: print every context as it is set (to decode a reproducer) */
#define fz_ctx(...) (fz_ctx(__VA_ARGS__), fprintf(stderr, "  [trace] %s\n", fz_ctx_str()))
#endif

#ifdef FZ_REPLAY
/* fuzz/replay.c: counts the failures of the current file */
void fz_replay_failure(const char *why, const char *ctx);
static void fz_fail(const char *why)
{
    fz_replay_failure(why, fz_ctx_str());
}
#else
static void fz_fail(const char *why)
{
    fprintf(stderr, "\n*** granflow contract violation: %s\n*** in: %s\n", why, fz_ctx_str());
    abort();
}
#endif

/* a contract check: NULL when kept */
static void fz_check(const char *why)
{
    if (why) fz_fail(why);
}

#define FZ_REQUIRE(cond, why)       \
    do {                            \
        if (!(cond)) fz_fail(why);  \
    } while (0)

static int fz_finite(double x) { return x - x == 0.0; }
static int fz_isnan(double x) { return x != x; }

/* bitwise equality (NaN payloads included) */
static int fz_same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

#endif
