#!/bin/sh
# make fuzz: run each libFuzzer harness for SECONDS on a copy of its seed
# corpus, then replay the grown corpora with the loop counts.
#   sh fuzz/run.sh BUILD_DIR SECONDS "LIBFUZZER_FLAGS" HARNESS...
# FUZZ_JOBS (default 2) harnesses run at once, each on one core.
# Fails (exit 1) when a harness reports a crash, an abort (a broken contract),
# a sanitizer error, a timeout or an out-of-memory, or when a replay fails.
fb=$1; secs=$2; flags=$3; shift 3
jobs=${FUZZ_JOBS:-2}
mkdir -p "$fb/corpus" "$fb/artifacts"

# one harness: fuzz, then write its summary line to $fb/$h.summary and
# "FAIL" to $fb/$h.status if it failed
run_one() {
    h=$1
    corpus="$fb/corpus/$h"
    mkdir -p "$corpus"
    rm -f "$fb/$h.status"
    # the committed corpus is copied, never modified (files kept from earlier runs stay)
    for f in fuzz/corpus/"$h"/*; do
        [ -f "$f" ] && { [ -e "$corpus/$(basename "$f")" ] || cp "$f" "$corpus/"; }
    done
    dict=""
    [ -f "fuzz/$h.dict" ] && dict="-dict=fuzz/$h.dict"
    log="$fb/$h.log"
    # shellcheck disable=SC2086
    "$fb/$h" "$corpus" -max_total_time="$secs" -timeout=5 -rss_limit_mb=2048 \
        -artifact_prefix="$fb/artifacts/$h-" -print_final_stats=1 $dict $flags > "$log" 2>&1
    rc=$?
    done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1)
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    [ -n "$runs" ] || runs=$(sed -n 's/^Done \([0-9]*\) runs.*/\1/p' "$log" | tail -n 1)
    tsec=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -n 1)
    cov=$(echo "$done_line" | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
    ft=$(echo "$done_line" | sed -n 's/.*ft: \([0-9]*\).*/\1/p')
    [ -n "$cov" ] || cov=$(grep -E 'cov: [0-9]+' "$log" | tail -n 1 | sed -n 's/.*cov: \([0-9]*\).*/\1/p')
    [ -n "$ft" ] || ft=$(grep -E 'ft: [0-9]+' "$log" | tail -n 1 | sed -n 's/.*ft: \([0-9]*\).*/\1/p')
    nfiles=$(ls "$corpus" | wc -l)
    rate="?"
    if [ -n "$runs" ] && [ -n "$tsec" ] && [ "$tsec" -gt 0 ]; then rate=$((runs / tsec)); fi
    line=$(printf '%-13s %10s execs %6s execs/s  cov %5s  ft %6s  corpus %5s files' \
        "$h" "${runs:-?}" "$rate" "${cov:-?}" "${ft:-?}" "$nfiles")
    if [ "$rc" -ne 0 ]; then
        {
            echo "FAIL $h (exit $rc):"
            grep -E 'granflow contract violation|\*\*\* in:|ERROR: (AddressSanitizer|libFuzzer|UndefinedBehaviorSanitizer)|runtime error|SUMMARY|Test unit written|^--- ' "$log" | head -20 | sed 's/^/    /'
            echo "    reproduce: $fb/$h <artifact>; decode: build it with -DFZ_TRACE (fuzz/fuzz_common.h)"
        } > "$fb/$h.failure"
        echo FAIL > "$fb/$h.status"
        line="$line  FAILED (exit $rc)"
    fi
    echo "$line" > "$fb/$h.summary"
}

# FUZZ_JOBS at a time
set -- "$@"
all="$*"
while [ $# -gt 0 ]; do
    batch=""
    i=0
    while [ $# -gt 0 ] && [ "$i" -lt "$jobs" ]; do
        batch="$batch $1"
        shift
        i=$((i + 1))
    done
    for h in $batch; do
        echo "== $h: fuzzing for $secs s (log: $fb/$h.log)"
        run_one "$h" &
    done
    wait
    for h in $batch; do
        [ -f "$fb/$h.failure" ] && [ -f "$fb/$h.status" ] && cat "$fb/$h.failure"
        cat "$fb/$h.summary"
    done
done

failed=""
summary=""
for h in $all; do
    [ -f "$fb/$h.status" ] && failed="$failed $h"
    summary="$summary
$(cat "$fb/$h.summary")"
done
echo
echo "== the grown corpora through the loop-count replay"
for h in $all; do
    if ! "$fb/replay_$h" "$fb/corpus/$h"; then failed="$failed replay_$h"; fi
done
echo
echo "== summary ($secs s per harness, $jobs at a time)$summary"
if [ -n "$failed" ]; then
    echo "fuzz: FAILED:$failed (artifacts in $fb/artifacts/)"
    exit 1
fi
echo "fuzz: no crash, contract violation, sanitizer report or timeout"
