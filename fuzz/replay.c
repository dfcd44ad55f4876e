/* Replay driver for the fuzz harnesses, without libFuzzer, with the loop
 * counts of granflow.h recorded (GRANFLOW_LOOP_HOOK, see fuzz/loop_hook.h).
 *
 * Two builds (fuzz/fuzz.mk):
 *   build/fuzz/replay_<harness> [--slower-than=MS] DIR|FILE...
 *       one harness (fuzz/<harness>.c linked in): feeds every file (every
 *       regular file of each directory, in name order) to its
 *       LLVMFuzzerTestOneInput (and lists the files slower than MS);
 *   build/test_loops [ROOT]   (FZ_REPLAY_ALL)
 *       every harness, each on ROOT/<harness> (default fuzz/corpus): the
 *       committed corpora as a regression test in `make test`.
 * Both print, per loop site of the header, the number of calls, the worst
 * trip count and the bound it had, how many calls ended at their bound and
 * how many exceeded it, and end with "<name>: N passed, M failed"
 * (tests/gf_test.h): one check per harness that every file kept the
 * contract (fuzz_common.h's fz_fail records instead of aborting here), and
 * one check per loop site that no count exceeded its bound. */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "loop_hook.h"

/* ---- loop counts ---- */

#define MAX_SITES 64
static struct {
    const char *site;
    long calls, worst, worst_bound, at_bound, over, max_bound;
} sites[MAX_SITES];
static int n_sites;

void gf_loop_record(const char *site, long n, long bound)
{
    int i;
    for (i = 0; i < n_sites; i++)
        if (sites[i].site == site || strcmp(sites[i].site, site) == 0) break;
    if (i == n_sites) {
        if (n_sites == MAX_SITES) return;
        memset(&sites[i], 0, sizeof sites[i]);
        sites[i].site = site;
        sites[i].worst = -1;
        n_sites++;
    }
    sites[i].calls++;
    if (n > sites[i].worst) {
        sites[i].worst = n;
        sites[i].worst_bound = bound;
    }
    if (bound > sites[i].max_bound) sites[i].max_bound = bound;
    if (n == bound) sites[i].at_bound++;
    /* a call rejected before its loop (n = 0, e.g. gf_root_newton with
       max_iter < 1, which still reports max_iter as the bound) ran nothing */
    if (n > bound && n > 0) {
        if (sites[i].over == 0)
            printf("FAIL loop %s: %ld iterations above its bound %ld\n", site, n, bound);
        sites[i].over++;
    }
}

static int cmp_site(const void *a, const void *b)
{
    return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static void print_table(void)
{
    const char *names[MAX_SITES];
    int i, j;
    for (i = 0; i < n_sites; i++) names[i] = sites[i].site;
    qsort(names, (size_t)n_sites, sizeof names[0], cmp_site);
    printf("  %-26s %10s %8s %12s %9s %5s\n", "loop site", "calls", "worst", "its bound", "at bound", "over");
    for (j = 0; j < n_sites; j++) {
        for (i = 0; i < n_sites && sites[i].site != names[j]; i++) continue;
        printf("  %-26s %10ld %8ld %12ld %9ld %5ld\n", sites[i].site, sites[i].calls, sites[i].worst,
               sites[i].worst_bound, sites[i].at_bound, sites[i].over);
    }
    if (n_sites == 0) printf("  (no loop site reached)\n");
}

/* ---- contract failures reported by the harness (fz_fail) ---- */

static const char *cur_file;
static long file_failures, total_failures, files_failed;

void fz_replay_failure(const char *why, const char *ctx)
{
    if (file_failures < 3) printf("FAIL %s: %s\n     in: %s\n", cur_file, why, ctx);
    file_failures++;
    total_failures++;
}

/* ---- files ---- */

typedef int (*fz_target)(const uint8_t *, size_t);

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double slowest;
static char slowest_name[512];
static double list_slower = -1; /* --slower-than=MS: print the files slower than MS */

static int run_file(fz_target t, const char *path)
{
    FILE *f = fopen(path, "rb");
    uint8_t *buf;
    long len;
    double t0;
    if (!f) {
        printf("FAIL cannot open %s\n", path);
        return 0;
    }
    fseek(f, 0, SEEK_END);
    len = ftell(f);
    fseek(f, 0, SEEK_SET);
    if (len < 0 || len > (1L << 24)) {
        fclose(f);
        printf("FAIL %s: not a corpus file (size %ld)\n", path, len);
        return 0;
    }
    /* an exact-size heap copy, so reads past the end are caught by ASan /
       valgrind in the sanitizer builds */
    buf = (uint8_t *)malloc(len ? (size_t)len : 1);
    if (!buf || fread(buf, 1, (size_t)len, f) != (size_t)len) {
        fclose(f);
        free(buf);
        printf("FAIL %s: read error\n", path);
        return 0;
    }
    fclose(f);
    cur_file = path;
    file_failures = 0;
    t0 = now();
    t(buf, (size_t)len);
    t0 = now() - t0;
    if (list_slower >= 0 && 1e3 * t0 > list_slower) printf("SLOW %.1f ms %s\n", 1e3 * t0, path);
    if (t0 > slowest) {
        slowest = t0;
        snprintf(slowest_name, sizeof slowest_name, "%s", path);
    }
    free(buf);
    if (file_failures) files_failed++;
    return 1;
}

static int cmp_str(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

/* every regular file of a directory (name order), or the file itself;
   returns the number of files run, -1 if path is missing */
static long run_path(fz_target t, const char *path)
{
    struct stat sb;
    DIR *d;
    struct dirent *e;
    char **names = NULL;
    size_t n = 0, cap = 0, i;
    long ran = 0;
    if (stat(path, &sb) != 0) return -1;
    if (!S_ISDIR(sb.st_mode)) return run_file(t, path);
    d = opendir(path);
    if (!d) return -1;
    while ((e = readdir(d)) != NULL) {
        char full[4096];
        if (e->d_name[0] == '.') continue;
        {
            size_t lp = strlen(path), ln = strlen(e->d_name);
            if (lp + ln + 2 > sizeof full) continue;
            memcpy(full, path, lp);
            full[lp] = '/';
            memcpy(full + lp + 1, e->d_name, ln + 1);
        }
        if (stat(full, &sb) != 0 || !S_ISREG(sb.st_mode)) continue;
        if (n == cap) {
            cap = cap ? 2 * cap : 256;
            names = (char **)realloc(names, cap * sizeof *names);
            if (!names) exit(2);
        }
        names[n] = (char *)malloc(strlen(full) + 1);
        if (!names[n]) exit(2);
        strcpy(names[n++], full);
    }
    closedir(d);
    qsort(names, n, sizeof *names, cmp_str);
    for (i = 0; i < n; i++) {
        ran += run_file(t, names[i]);
        free(names[i]);
    }
    free(names);
    return ran;
}

static int passed, failed;

static void check(int ok) { if (ok) passed++; else failed++; }

static void site_checks(void)
{
    int i;
    for (i = 0; i < n_sites; i++) check(sites[i].over == 0);
}

#ifdef FZ_REPLAY_ALL

int fz_one_bessel(const uint8_t *, size_t);
int fz_one_roots(const uint8_t *, size_t);
int fz_one_flow(const uint8_t *, size_t);
int fz_one_inverse(const uint8_t *, size_t);
int fz_one_cli(const uint8_t *, size_t);

int main(int argc, char **argv)
{
    static const struct {
        const char *name;
        fz_target t;
    } h[] = {{"fuzz_bessel", fz_one_bessel}, {"fuzz_roots", fz_one_roots}, {"fuzz_flow", fz_one_flow},
             {"fuzz_inverse", fz_one_inverse}, {"fuzz_cli", fz_one_cli}};
    const char *root = argc > 1 ? argv[1] : "fuzz/corpus";
    double t_all = now();
    size_t k;
    printf("test_loops: the fuzz corpora under %s through every harness, with the header's loop counts\n", root);
    for (k = 0; k < sizeof h / sizeof h[0]; k++) {
        char dir[4096];
        long before = files_failed, ran;
        double t0 = now();
        snprintf(dir, sizeof dir, "%s/%s", root, h[k].name);
        ran = run_path(h[k].t, dir);
        printf("  %-13s %5ld files, %ld broke the contract, %.2f s\n", h[k].name, ran < 0 ? 0 : ran,
               files_failed - before, now() - t0);
        if (ran <= 0) printf("FAIL %s: no corpus files in %s\n", h[k].name, dir);
        check(ran > 0 && files_failed == before);
    }
    print_table();
    site_checks();
    printf("  total %.2f s; slowest file %.2f ms (%s)\n", now() - t_all, 1e3 * slowest, slowest_name);
    printf("test_loops: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}

#else

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int main(int argc, char **argv)
{
    const char *name = strrchr(argv[0], '/') ? strrchr(argv[0], '/') + 1 : argv[0];
    long ran = 0;
    int i;
    double t0 = now();
    if (argc > 1 && strncmp(argv[1], "--slower-than=", 14) == 0) {
        list_slower = atof(argv[1] + 14);
        argv++;
        argc--;
    }
    if (argc < 2) {
        fprintf(stderr, "usage: %s [--slower-than=MS] DIR|FILE...\n", argv[0]);
        return 2;
    }
    for (i = 1; i < argc; i++) {
        long r = run_path(LLVMFuzzerTestOneInput, argv[i]);
        if (r < 0) printf("FAIL %s: no such file or directory\n", argv[i]);
        else ran += r;
    }
    printf("%s: %ld files, %ld broke the contract, %.2f s (slowest %.2f ms: %s)\n", name, ran, files_failed,
           now() - t0, 1e3 * slowest, slowest_name);
    print_table();
    check(ran > 0 && files_failed == 0);
    site_checks();
    printf("%s: %d passed, %d failed\n", name, passed, failed);
    return failed ? 1 : 0;
}

#endif
