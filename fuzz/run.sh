#!/bin/sh
# make fuzz: run each libFuzzer harness for SECONDS on a copy of its seed
# corpus, then replay the grown corpora with the loop counts.
#   sh fuzz/run.sh BUILD_DIR SECONDS "LIBFUZZER_FLAGS" HARNESS...
# Fails (exit 1) when a harness reports a crash, an abort (a broken contract),
# a sanitizer error, a timeout or an out-of-memory, or when a replay fails.
fb=$1; secs=$2; flags=$3; shift 3
mkdir -p "$fb/corpus" "$fb/artifacts"
failed=""
summary=""
for h in "$@"; do
    corpus="$fb/corpus/$h"
    mkdir -p "$corpus"
    # the committed corpus is copied, never modified (files kept from earlier runs stay)
    for f in fuzz/corpus/"$h"/*; do
        [ -f "$f" ] && { [ -e "$corpus/$(basename "$f")" ] || cp "$f" "$corpus/"; }
    done
    dict=""
    [ -f "fuzz/$h.dict" ] && dict="-dict=fuzz/$h.dict"
    log="$fb/$h.log"
    echo "== $h: fuzzing for $secs s (log: $log)"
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
        echo "FAIL $h (exit $rc):"
        grep -E 'granflow contract violation|\*\*\* in:|ERROR: (AddressSanitizer|libFuzzer|UndefinedBehaviorSanitizer)|runtime error|SUMMARY|Test unit written|^--- ' "$log" | head -20 | sed 's/^/    /'
        echo "    reproduce: $fb/$h <artifact>; decode: build it with -DFZ_TRACE (fuzz/fuzz_common.h)"
        failed="$failed $h"
        line="$line  FAILED (exit $rc)"
    fi
    echo "$line"
    summary="$summary
$line"
done
echo
echo "== the grown corpora through the loop-count replay"
for h in "$@"; do
    if ! "$fb/replay_$h" "$fb/corpus/$h"; then failed="$failed replay_$h"; fi
done
echo
echo "== summary ($secs s per harness)$summary"
if [ -n "$failed" ]; then
    echo "fuzz: FAILED:$failed (artifacts in $fb/artifacts/)"
    exit 1
fi
echo "fuzz: no crash, contract violation, sanitizer report or timeout"
