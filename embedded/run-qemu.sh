#!/bin/sh
# embedded/run-qemu.sh BOARD:PROGRAM.elf ... - run cross-compiled test
# programs under qemu-system-arm with semihosting (make cross-test).
#
# Each program's output goes to the terminal and to PROGRAM.log.  A program
# passes when QEMU exits 0 (the semihosting exit status is main's return
# value) and it printed a "name: N passed, 0 failed" line.  A crash (the
# fault handlers exit 134), a stack overflow (135), a timeout (124) or a
# missing result line is one failure.  One summary line per program, then
# "cross-test: N passed, M failed"; exits nonzero on any failure.
#
# Environment: CROSS_QEMU (qemu-system-arm), CROSS_QEMU_FLAGS,
# CROSS_TIMEOUT (seconds per program, default 300).
qemu=${CROSS_QEMU:-qemu-system-arm}
flags=${CROSS_QEMU_FLAGS:--nographic -semihosting-config enable=on,target=native}
tmo=${CROSS_TIMEOUT:-300}
passed=0; failed=0; summary=""
now() { date +%s.%N; }
for arg in "$@"; do
    board=${arg%%:*}; elf=${arg#*:}; log=${elf%.elf}.log
    variant=$(basename "$(dirname "$elf")")
    echo "=== $board ($variant): $elf"
    t0=$(now)
    # shellcheck disable=SC2086
    timeout -k 10 "$tmo" "$qemu" -M "$board" $flags -kernel "$elf" </dev/null >"$log" 2>&1
    rc=$?
    t1=$(now)
    secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
    cat "$log"
    line=$(grep -E '^[A-Za-z0-9_]+: [0-9]+ passed, [0-9]+ failed$' "$log" | tail -n 1)
    if [ -z "$line" ]; then
        p=0; f=1; why="no result line"
    else
        p=$(echo "$line" | sed -E 's/^[^:]+: ([0-9]+) passed.*/\1/')
        f=$(echo "$line" | sed -E 's/.* ([0-9]+) failed$/\1/')
        why=""
    fi
    case $rc in
        0) ;;
        124|137) why="timeout after ${tmo} s"; [ "$f" -eq 0 ] && f=1 ;;
        134) why="fault (exit 134)"; [ "$f" -eq 0 ] && f=1 ;;
        135) why="stack overflow (exit 135)"; [ "$f" -eq 0 ] && f=1 ;;
        *) [ -z "$why" ] && why="exit status $rc"; [ "$f" -eq 0 ] && f=1 ;;
    esac
    passed=$((passed + p)); failed=$((failed + f))
    name=$(basename "$elf" .elf)
    s="$variant/$name: $p passed, $f failed, exit $rc, $secs s${why:+ ($why)}"
    echo "--- $s"
    summary="$summary
  $s"
done
echo "=== cross-test summary ($qemu, timeout ${tmo} s per program):$summary"
echo "cross-test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
