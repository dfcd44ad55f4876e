/* embedded/fig_count.c - instructions per call on the target, for
 * `make embedded-figures`.  Run under `qemu-system-arm -icount shift=0`,
 * where every guest instruction advances virtual time by exactly 1 ns; the
 * MPS2 dual timer (CMSDK APB, 25 MHz PCLK, a 32-bit down-counter at
 * 0x40002000) then ticks once per 40 instructions.  The ratio is measured,
 * not assumed, with a loop of known length.  QEMU counts instructions, not
 * cycles: on a real Cortex-M3/M4 (no cache, zero-wait memory) cycles are
 * roughly 1.2-1.5x the instruction count (loads, taken branches, the
 * multi-cycle soft-float helpers' multiplies); DWT->CYCCNT is not modelled
 * by QEMU 7.2.  Prints "name: N passed, M failed" like the tests, so it
 * can also run in cross-test (it does not by default). */
#include <stdint.h>
#include <stdio.h>

#include "granflow.h"

#define TIMER1_LOAD (*(volatile uint32_t *)0x40002000u)
#define TIMER1_VALUE (*(volatile uint32_t *)0x40002004u)
#define TIMER1_CONTROL (*(volatile uint32_t *)0x40002008u)

#define DEG (3.14159265358979323846 / 180.0)

static int passed, failed;

static uint32_t ticks(void) { return TIMER1_VALUE; } /* counts down */

static void spin(uint32_t n) /* 2 instructions per iteration */
{
    __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
}

static double per_tick; /* instructions per timer tick */

static double calibrate(void)
{
    uint32_t t0, t1, t2, t3;
    t0 = ticks();
    spin(1000000u);
    t1 = ticks();
    t2 = ticks();
    spin(3000000u);
    t3 = ticks();
    /* the difference cancels the call and read overhead: 4e6 instructions */
    return 4e6 / ((double)(t2 - t3) - (double)(t0 - t1));
}

/* Stack used by one gf_flow_solve, measured: paint 8 KB below SP, solve,
 * find the lowest overwritten word.  A check of the static bound that
 * `make embedded-figures` computes from the .su/.ci files. */
#define PAINT_WORDS 2048u
#define PAINT 0xC0FFEE11u

static __attribute__((noinline)) size_t solve_stack(const gf_material *m, gf_real alpha, gf_real h,
                                                    gf_flow *f)
{
    volatile uint32_t *sp, *p;
    uint32_t i;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    for (i = 1; i <= PAINT_WORDS; i++) sp[-(int32_t)i] = PAINT;
    (void)gf_flow_solve(m, alpha, h, f);
    for (p = sp - PAINT_WORDS; p < sp && *p == PAINT; p++) {
    }
    return (size_t)((const volatile char *)sp - (const volatile char *)p);
}

typedef struct {
    const char *name;
    double alpha_deg, h;
} flow_case;

int main(void)
{
    static const flow_case cases[] = {
        {"system 1, 25 deg, h = 10", 25.0, 10.0},   {"system 1, 25 deg, h = 40", 25.0, 40.0},
        {"system 1, 30 deg, h = 20", 30.0, 20.0},   {"system 1, 22 deg, h = 1000", 22.0, 1000.0},
        {"system 1, 32 deg, h = 15", 32.0, 15.0},   {"system 1, 25 deg, h = 2 (stops)", 25.0, 2.0},
    };
    static const double bessel_x[] = {0.3, 3.0, 30.0, 3000.0};
    enum { REPS = 8 };
    gf_material m;
    gf_flow f;
    gf_point p;
    volatile gf_real sink = 0;
    double worst = 0.0;
    size_t stack_max = 0;
    unsigned i, r;
    int st;

    TIMER1_CONTROL = 0;
    TIMER1_LOAD = 0xFFFFFFFFu;
    TIMER1_CONTROL = 0x82u; /* enable, free-running, 32-bit, prescale 1 */
    per_tick = calibrate();
    printf("calibration: %.3f instructions per timer tick (40 expected with -icount shift=0)\n",
           per_tick);
    if (!(per_tick > 39.9 && per_tick < 40.1)) {
        printf("FAIL: not run under -icount shift=0; the counts below are meaningless\n");
        failed++;
    } else {
        passed++;
    }

    st = gf_material_from_limits((gf_real)(20.7 * DEG), (gf_real)(32.8 * DEG),
                                 (gf_real)GF_A1_THEORY, &m);
    if (st != GF_OK) failed++;
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        uint32_t t0, t1;
        double n;
        t0 = ticks();
        for (r = 0; r < REPS; r++)
            st = gf_flow_solve(&m, (gf_real)(cases[i].alpha_deg * DEG), (gf_real)cases[i].h, &f);
        t1 = ticks();
        n = (double)(t0 - t1) * per_tick / REPS;
        if (n > worst) worst = n;
        printf("gf_flow_solve  %-32s status %d  %9.0f instructions\n", cases[i].name, st, n);
    }
    printf("gf_flow_solve  worst of the cases above: %.0f instructions\n", worst);
    for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        size_t used = solve_stack(&m, (gf_real)(cases[i].alpha_deg * DEG), (gf_real)cases[i].h, &f);
        if (used > stack_max) stack_max = used;
    }
    printf("gf_flow_solve  stack measured (painted), deepest of the cases: %u bytes\n",
           (unsigned)stack_max);
    if (stack_max == 0 || stack_max >= 4u * PAINT_WORDS) failed++;
    else passed++;

    (void)gf_flow_solve(&m, (gf_real)(25.0 * DEG), (gf_real)40.0, &f);
    {
        uint32_t t0 = ticks(), t1;
        for (r = 0; r < REPS; r++) {
            (void)gf_flow_at(&f, (gf_real)(r * 5.0), &p);
            sink = p.u;
        }
        t1 = ticks();
        printf("gf_flow_at     h = 40, z = 0..35 (mean)             %9.0f instructions\n",
               (double)(t0 - t1) * per_tick / REPS);
    }
    for (i = 0; i < sizeof bessel_x / sizeof bessel_x[0]; i++) {
        gf_real x = (gf_real)bessel_x[i];
        gf_real xi = x < 80 ? x : (gf_real)80.0; /* I0 overflows float beyond 91.9 */
        uint32_t t0, t1, t2, t3;
        t0 = ticks();
        for (r = 0; r < REPS; r++) sink = gf_bessel_j0(x);
        t1 = ticks();
        for (r = 0; r < REPS; r++) sink = gf_bessel_i0(xi);
        t2 = ticks();
        for (r = 0; r < REPS; r++) sink = gf_bessel_y1(x);
        t3 = ticks();
        printf("gf_bessel j0 %9.0f  i0 %9.0f  y1 %9.0f instructions at x = %g (i0: min(x, 80))\n",
               (double)(t0 - t1) * per_tick / REPS, (double)(t1 - t2) * per_tick / REPS,
               (double)(t2 - t3) * per_tick / REPS, bessel_x[i]);
    }
    (void)sink;
    printf("fig_count: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
