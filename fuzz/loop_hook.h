/* The loop-count hook of granflow.h for the replay builds (fuzz/replay.c).
 *
 * granflow.h calls GRANFLOW_LOOP_HOOK(site, iterations, bound) wherever a
 * loop that can end early ends (site is a string literal).  The replay
 * builds are compiled with
 *     -include fuzz/loop_hook.h
 *     '-DGRANFLOW_LOOP_HOOK(site,n,bound)=gf_loop_record(site,n,bound)'
 * so that this declaration precedes the header in every translation unit;
 * fuzz/replay.c defines gf_loop_record.  The libFuzzer builds leave the
 * hook empty (the header's default). */
#ifndef FZ_LOOP_HOOK_H
#define FZ_LOOP_HOOK_H

#ifdef __cplusplus
extern "C" {
#endif
void gf_loop_record(const char *site, long iterations, long bound);
#ifdef __cplusplus
}
#endif

#endif
