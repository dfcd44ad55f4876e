#!/bin/sh
# Drives the granflow command-line tool (examples/granflow_cli.c):
#   sh tests/test_cli.sh build/granflow
# --help for every command, exit codes (0 ok, 1 no steady flow, 2 bad input),
# CSV headers and numeric fields (awk), JSON validity (python3 if present),
# error messages on stderr, and agreement with the library (a small C program
# compiled from granflow.h when a C compiler is present, else fixed values).
# Ends with one line "test_cli: N passed, M failed"; exit status 1 if M > 0.

BIN=${1:-build/granflow}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
passed=0
failed=0
skipped=0
T=$(mktemp -d "${TMPDIR:-/tmp}/test_cli.XXXXXX") || exit 2
trap 'rm -rf "$T"' EXIT INT TERM

S1="--alpha-min 20.7 --alpha-max 32.8"   # Pouliquen's system 1 (Table I)

ok() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAIL: $*"; }
skip() { skipped=$((skipped + 1)); echo "SKIP: $*"; }
check() { # check DESCRIPTION COMMAND...: passes when COMMAND succeeds
    d=$1; shift
    if "$@"; then ok; else fail "$d"; fi
}

# run ARGS...: stdout in $T/out, stderr in $T/err, exit status in $rc
run() {
    "$BIN" "$@" >"$T/out" 2>"$T/err"
    rc=$?
    cat "$T/out" >>"$T/allout"
}

if [ ! -x "$BIN" ]; then
    echo "test_cli: $BIN is not an executable"
    echo "test_cli: 0 passed, 1 failed"
    exit 1
fi

# Python for the JSON checks: /usr/bin/python3 first, then any python3.
PY=
if [ "${GF_TEST_NO_PYTHON:-0}" = 1 ]; then PY=
elif [ -x /usr/bin/python3 ]; then PY=/usr/bin/python3
elif command -v python3 >/dev/null 2>&1; then PY=$(command -v python3)
fi
# json_ok COMMAND: $T/out is one valid JSON object with that "command" and a
# "status" string; NaN / Infinity literals are rejected.
json_ok() {
    if [ -z "$PY" ]; then skip "JSON parse of '$1' output (no python3)"; return; fi
    if "$PY" -c '
import json, sys
def bad(x): raise ValueError("non-finite literal " + x)
d = json.load(open(sys.argv[1]), parse_constant=bad)
assert isinstance(d, dict), "not an object"
assert d.get("command") == sys.argv[2], "command %r" % d.get("command")
assert isinstance(d.get("status"), str), "no status string"
' "$T/out" "$1" 2>"$T/pyerr"; then ok; else fail "JSON of '$1': $(tail -n 1 "$T/pyerr")"; fi
}
# json_expr PYTHON-EXPRESSION DESCRIPTION: evaluates with d = the parsed $T/out
json_expr() {
    if [ -z "$PY" ]; then skip "JSON check: $2 (no python3)"; return; fi
    if "$PY" -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert eval(sys.argv[2]), sys.argv[2]
' "$T/out" "$1" 2>"$T/pyerr"; then ok; else fail "JSON: $2: $(tail -n 1 "$T/pyerr")"; fi
}

# csv_numeric FIRST LAST: rows 2.. of $T/out have numeric fields FIRST..LAST
csv_numeric() {
    awk -F, -v a="$1" -v b="$2" '
        NR > 1 { for (i = a; i <= b; ++i)
                     if ($i !~ /^-?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?$/) bad = 1; rows++ }
        END { exit (bad || rows == 0) }' "$T/out"
}
# csv_field NAME: the value of column NAME in row 2 of $T/out
csv_field() {
    awk -F, -v n="$1" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == n) c = i }
                       NR == 2 && c { print $c }' "$T/out"
}
# near A B TOL: |A - B| <= TOL * max(1, |B|)
near() {
    awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN {
        if (a == "" || b == "") exit 1
        d = a - b; if (d < 0) d = -d; m = b < 0 ? -b : b; if (m < 1) m = 1
        exit !(d <= t * m) }'
}
header_is() { [ "$(head -n 1 "$T/out")" = "$1" ]; }
lines_are() { [ "$(wc -l <"$T/out" | tr -d ' ')" = "$1" ]; }
rc_is() { [ "$rc" -eq "$1" ]; }
err_empty() { [ ! -s "$T/err" ]; }
err_nonempty() { [ -s "$T/err" ]; }
out_empty() { [ ! -s "$T/out" ]; }
out_has() { grep -q -- "$1" "$T/out"; }
err_has() { grep -q -- "$1" "$T/err"; }

# --- help ----------------------------------------------------------------------
run --help
check "top-level --help exits 0" rc_is 0
check "top-level --help prints usage" out_has "Usage: granflow COMMAND"
check "top-level --help lists every command" sh -c \
    'for c in limits hstop solve profile friction fit; do grep -q "^  $c " "$1" || exit 1; done' \
    sh "$T/out"
for c in limits hstop solve profile friction fit; do
    run "$c" --help
    check "$c --help exits 0" rc_is 0
    check "$c --help prints its usage to stdout" out_has "Usage: granflow $c"
    check "$c --help writes nothing to stderr" err_empty
done
run
check "no command exits 2" rc_is 2

# --- limits ------------------------------------------------------------------
run limits $S1
check "limits exits 0" rc_is 0
check "limits table: alpha_max printed as 32.8" out_has "^alpha_max_deg  *32\.8$"
check "limits table: alpha_min printed as 20.7" out_has "^alpha_min_deg  *20\.7$"
check "limits table: mu_E 0.4175..." out_has "^mu_e  *0\.4175"
run limits $S1 --csv
check "limits --csv exits 0" rc_is 0
check "limits --csv header" header_is "alpha_min_deg,alpha_max_deg,alpha_max_basal_deg,mu_e,e_eff,a1"
check "limits --csv: header + one row" lines_are 2
check "limits --csv: 6 numeric fields" csv_numeric 1 6
check "limits --csv: alpha_max = 32.8" near "$(csv_field alpha_max_deg)" 32.8 1e-12
check "limits --csv: mu_E = 0.41751878431" near "$(csv_field mu_e)" 0.41751878431038064 1e-12
check "limits --csv: a1 theory" near "$(csv_field a1)" 1.1390305137971455 1e-15
run limits $S1 --json
check "limits --json exits 0" rc_is 0
json_ok limits
json_expr 'abs(d["fields"]["alpha_max_deg"] - 32.8) < 1e-12 and d["status"] == "success"' \
    "limits alpha_max_deg"
run limits --mu-e 0.41751878431038064 --e-eff 0.56914127463588615 --a1 theory --csv
check "limits by mu-e/e-eff: alpha_min 20.7" near "$(csv_field alpha_min_deg)" 20.7 1e-12
run limits $S1 --a1 1.5 --csv
check "limits --a1 1.5 exits 0" rc_is 0
check "limits --a1 1.5: a1 echoed" near "$(csv_field a1)" 1.5 0

# --- hstop -------------------------------------------------------------------
run hstop $S1 --alpha-from 22 --alpha-to 30 --alpha-step 2 --csv
check "hstop range exits 0" rc_is 0
check "hstop --csv header" header_is "alpha_deg,h_stop,status"
check "hstop --csv: 5 rows" lines_are 6
check "hstop --csv: numeric alpha, h_stop" csv_numeric 1 2
check "hstop --csv: h_stop decreases with alpha" awk -F, \
    'NR > 2 && !($2 < p) { bad = 1 } NR > 1 { p = $2 } END { exit bad }' "$T/out"
check "hstop --csv: status success" awk -F, 'NR > 1 && $3 != "success" { bad = 1 } END { exit bad }' "$T/out"
cp "$T/out" "$T/hstop.csv"
run hstop $S1 --alpha-from 18 --alpha-to 24 --alpha-step 2 --csv
check "hstop range across alpha_min exits 0" rc_is 0
check "hstop range: no flow printed as -, stops" out_has "^18,-,stops$"
run hstop $S1 --alpha-from 18 --alpha-to 24 --alpha-step 2 --json
json_ok hstop
json_expr 'd["rows"][0]["h_stop"] is None and d["rows"][0]["status"] == "stops" and len(d["rows"]) == 4' \
    "hstop null where no flow"
run hstop $S1 --alpha 15
check "hstop --alpha 15 (below alpha_min) exits 1" rc_is 1
check "hstop --alpha 15 explains the regime" err_has "alpha_min"
run hstop $S1 --alpha 25
check "hstop --alpha 25 exits 0" rc_is 0

# --- solve -------------------------------------------------------------------
SOLVE_HDR="alpha_deg,h,eta_core,xi_core,nu_core,k,ell,m,eta_b,xi_b,h_stop,h_min,b,u_b,u_ell,u_surface,ubar,ubar_ratio,beta,flow_rate,flux_error_surface,flux_error_basal"
run solve $S1 --alpha 25 --h 20
check "solve exits 0" rc_is 0
check "solve table has ubar" out_has "^ubar  *[0-9]"
run solve $S1 --alpha 25 --h 20 --csv
check "solve --csv exits 0" rc_is 0
check "solve --csv header" header_is "$SOLVE_HDR"
check "solve --csv: header + one row" lines_are 2
check "solve --csv: 22 numeric fields" csv_numeric 1 22
check "solve --csv: h = 20" near "$(csv_field h)" 20 0
check "solve --csv: flow_rate = h ubar" near "$(csv_field flow_rate)" "$(awk -v u="$(csv_field ubar)" 'BEGIN { printf "%.17g", 20 * u }')" 1e-13
check "solve --csv: h_stop < h_min < h" awk -F, -v hs="$(csv_field h_stop)" -v hm="$(csv_field h_min)" 'BEGIN { exit !(hs < hm && hm < 20) }'
cp "$T/out" "$T/solve.csv"
run solve $S1 --alpha=25 --h=20 --csv
check "solve --opt=value form" cmp -s "$T/out" "$T/solve.csv"
run solve $S1 --alpha 25 --h 20 --json
check "solve --json exits 0" rc_is 0
json_ok solve
json_expr 'd["status"] == "success" and d["alpha_deg"] == 25 and all(isinstance(v, float) or isinstance(v, int) for v in d["fields"].values())' \
    "solve fields all numbers"
run solve $S1 --alpha 25 --h 20 --a1 1.5 --csv
check "solve --a1 1.5 exits 0 and differs" sh -c '[ "$0" -eq 0 ] && ! cmp -s "$1" "$2"' "$rc" "$T/out" "$T/solve.csv"

# the model's "no steady flow": exit 1, gf_strerror and the regime on stderr
run solve $S1 --alpha 15 --h 20
check "solve at 15 deg (system 1) exits 1" rc_is 1
check "solve at 15 deg: gf_strerror on stderr" err_has "the flow stops"
check "solve at 15 deg: regime alpha <= alpha_min" err_has "alpha_min"
check "solve at 15 deg: no table on stdout" out_empty
run solve $S1 --alpha 15 --h 20 --json
check "solve --json at 15 deg exits 1" rc_is 1
json_ok solve
json_expr 'd["status"] == "stops" and d["fields"]["ubar"] is None' "solve no-flow JSON has null ubar"
run solve $S1 --alpha 33 --h 20
check "solve at 33 deg exits 1 (accelerates)" rc_is 1
check "solve at 33 deg: regime alpha_max" err_has "alpha_max"
run solve $S1 --alpha 25 --h 1.5
check "solve h < h_stop exits 1" rc_is 1
check "solve h < h_stop: regime h_stop" err_has "h_stop"
run solve $S1 --alpha 25 --h 3
check "solve h_stop < h < h_min exits 1 (shallow)" rc_is 1
check "solve shallow: regime h_min" err_has "h_min"

# --- profile -----------------------------------------------------------------
run profile $S1 --alpha 25 --h 20 --n 5 --csv
check "profile exits 0" rc_is 0
check "profile --csv header" header_is "z,u,w,nu,nu_smooth,eta,layer"
check "profile --csv: 5 rows" lines_are 6
check "profile --csv: numeric z,u,w,nu,nu_smooth,eta" csv_numeric 1 6
check "profile --csv: z from 0 to h, u non-decreasing, basal..surface" awk -F, '
    NR == 2 && !($1 == 0 && $7 == "basal") { bad = 1 }
    NR > 2 && !($2 >= pu) { bad = 1 }
    NR > 1 { pu = $2; last = $1; ll = $7 }
    END { exit bad || last != 20 || ll != "surface" }' "$T/out"
run profile $S1 --alpha 25 --h 20 --n 3 --json
json_ok profile
json_expr 'len(d["rows"]) == 3 and d["rows"][0]["layer"] == "basal" and d["rows"][-1]["z"] == 20' "profile rows"
run profile $S1 --alpha 25 --h 20
check "profile default --n 11" sh -c '[ "$0" -eq 0 ] && [ "$(grep -c "core\|basal\|surface" "$1")" -ge 11 ]' "$rc" "$T/out"
run profile $S1 --alpha 15 --h 20
check "profile at 15 deg exits 1" rc_is 1

# --- friction ----------------------------------------------------------------
run friction $S1 --h 20 --ubar 8.2241167448949284 --csv
check "friction exits 0" rc_is 0
check "friction --csv header" header_is "h,ubar,mu_b,alpha_deg,regime"
check "friction --csv numeric" csv_numeric 1 4
check "friction inverts solve: alpha = 25 deg" near "$(csv_field alpha_deg)" 25 1e-9
check "friction regime model" out_has ",model$"
run friction $S1 --h 2 --ubar 1 --json
check "friction extension exits 0" rc_is 0
json_ok friction
json_expr 'd["regime"] == "extension"' "friction extension regime"
run friction $S1 --h 20 --ubar 0 --csv
check "friction ubar 0 (static) exits 0" rc_is 0

# --- fit ---------------------------------------------------------------------
awk -F, 'NR > 1 { print $1, $2 }' "$T/hstop.csv" >"$T/pts.txt"
printf '# alpha_deg h_stop\n\n' | cat - "$T/pts.txt" >"$T/pts2.txt"
run fit --data "$T/pts2.txt" --csv
check "fit exits 0" rc_is 0
check "fit --csv header" header_is "mu_e,e_eff,a1,rms,alpha_min_deg,alpha_max_deg"
check "fit --csv numeric" csv_numeric 1 6
check "fit recovers system 1 mu_E" near "$(csv_field mu_e)" 0.41751878431038064 1e-6
check "fit recovers system 1 e_eff" near "$(csv_field e_eff)" 0.56914127463588615 1e-6
run fit --data - --json <"$T/pts.txt"
check "fit from stdin exits 0" rc_is 0
json_ok fit
json_expr 'd["points"] == 5 and abs(d["fields"]["alpha_max_deg"] - 32.8) < 1e-4' "fit alpha_max"
printf '22 3.5\n24 oops\n' >"$T/badpts.txt"
run fit --data "$T/badpts.txt"
check "fit with a malformed line exits 2" rc_is 2
check "fit malformed line: message names the line" err_has ":2:"
printf '22 3.5\n' | "$BIN" fit --data - >/dev/null 2>"$T/err"; rc=$?
check "fit with one point exits 2" rc_is 2
run fit --data "$T/does-not-exist"
check "fit with a missing file exits 2" rc_is 2

# --- bad input: exit 2, message on stderr, nothing on stdout --------------------
bad() { # bad DESCRIPTION ARGS...
    d=$1; shift
    run "$@"
    if [ "$rc" -eq 2 ] && [ -s "$T/err" ] && [ ! -s "$T/out" ]; then ok
    else fail "$d: exit $rc, stderr '$(head -n 1 "$T/err")'"; fi
}
bad "unknown subcommand" frobnicate
bad "unknown option" solve $S1 --alpha 25 --h 20 --frob
bad "option of another command" limits $S1 --h 20
bad "missing value" solve $S1 --alpha 25 --h
bad "missing value before option" solve $S1 --alpha --h 20
bad "non-numeric value" solve $S1 --alpha 25 --h abc
bad "trailing garbage" solve $S1 --alpha 25x --h 20
bad "empty value" solve $S1 --alpha= --h 20
bad "NaN" solve $S1 --alpha nan --h 20
bad "NaN depth" solve $S1 --alpha 25 --h NaN
bad "inf" solve $S1 --alpha 25 --h inf
bad "overflow" solve $S1 --alpha 25 --h 1e999
bad "negative h" solve $S1 --alpha 25 --h -3
bad "zero h" profile $S1 --alpha 25 --h 0
bad "alpha 95 deg" solve $S1 --alpha 95 --h 20
bad "alpha 0 deg" hstop $S1 --alpha 0
bad "e_eff 1.5" solve --mu-e 0.4 --e-eff 1.5 --alpha 25 --h 20
bad "mu_E negative" limits --mu-e -0.4 --e-eff 0.5
bad "alpha-min > alpha-max" limits --alpha-min 30 --alpha-max 20
bad "alpha-max 95" limits --alpha-min 20 --alpha-max 95
bad "both material forms" limits $S1 --mu-e 0.4 --e-eff 0.5
bad "half a material" limits --mu-e 0.4
bad "no material" solve --alpha 25 --h 20
bad "a1 negative" limits $S1 --a1 -1
bad "a1 word" limits $S1 --a1 foo
bad "missing --h" solve $S1 --alpha 25
bad "missing --alpha" solve $S1 --h 20
bad "negative ubar" friction $S1 --h 20 --ubar -1
bad "profile --n 1" profile $S1 --alpha 25 --h 20 --n 1
bad "profile --n 2.5" profile $S1 --alpha 25 --h 20 --n 2.5
bad "hstop step 0" hstop $S1 --alpha-from 22 --alpha-to 30 --alpha-step 0
bad "hstop to < from" hstop $S1 --alpha-from 30 --alpha-to 22
bad "hstop alpha and range" hstop $S1 --alpha 25 --alpha-from 22 --alpha-to 30
bad "csv and json" limits $S1 --csv --json
bad "stray argument" limits $S1 extra
bad "fit without --data" fit
bad "fit: flag with value" limits $S1 --csv=1

# never a NaN/inf printed as a result, in any stdout above (stderr may quote
# the bad input, e.g. "got 'nan'")
check "no NaN or inf in any result on stdout" sh -c '! grep -qiw -e nan -e inf -e infinity "$1"' sh "$T/allout"

# --- agreement with the library, to printed precision --------------------------
if command -v "${CC:-cc}" >/dev/null 2>&1 && [ -f "$ROOT/granflow.h" ]; then
    cat >"$T/ref.c" <<'EOF'
#include <stdio.h>
#include <math.h>
#define GRANFLOW_IMPLEMENTATION
#include "granflow.h"
#define DEG (3.14159265358979323846 / 180.0)
int main(void)
{
    gf_material m;
    gf_flow f;
    double hs, mu;
    if (gf_material_from_limits(20.7 * DEG, 32.8 * DEG, GF_A1_THEORY, &m) != GF_OK) return 1;
    if (gf_h_stop(&m, 24.0 * DEG, &hs) != GF_OK) return 1;
    if (gf_flow_solve(&m, 25.0 * DEG, 20.0, &f) != GF_OK) return 1;
    if (gf_friction(&m, 20.0, 10.0, &mu) != GF_OK) return 1;
    printf("%.17g %.17g %.17g %.17g %.17g %.17g\n", m.mu_e, m.e_eff, hs, f.ubar, f.b, mu);
    return 0;
}
EOF
    if "${CC:-cc}" -std=c99 -O2 -I"$ROOT" "$T/ref.c" -o "$T/ref" -lm 2>"$T/ccerr" && "$T/ref" >"$T/refout"; then
        set -- $(cat "$T/refout")
        r_mu=$1 r_e=$2 r_hs=$3 r_ubar=$4 r_b=$5 r_fr=$6
        run limits $S1 --csv
        check "library: mu_E equal to 17 digits" [ "$(csv_field mu_e)" = "$r_mu" ]
        check "library: e_eff equal to 17 digits" [ "$(csv_field e_eff)" = "$r_e" ]
        run hstop $S1 --alpha 24 --csv
        check "library: h_stop(24 deg) equal" [ "$(awk -F, 'NR == 2 { print $2 }' "$T/out")" = "$r_hs" ]
        run solve $S1 --alpha 25 --h 20 --csv
        check "library: ubar(25 deg, h 20) equal" [ "$(csv_field ubar)" = "$r_ubar" ]
        check "library: b(25 deg, h 20) equal" [ "$(csv_field b)" = "$r_b" ]
        run friction $S1 --h 20 --ubar 10 --csv
        check "library: mu_b(20, 10) equal" [ "$(csv_field mu_b)" = "$r_fr" ]
        run solve $S1 --alpha 25 --h 20
        check "library: table ubar to 6 digits" out_has "^ubar  *$(awk -v u="$r_ubar" 'BEGIN { printf "%.6g", u }')$"
    else
        fail "reference program from granflow.h did not build or run: $(head -n 1 "$T/ccerr")"
    fi
else
    skip "library cross-check (no C compiler); fixed values checked above"
fi

[ "$skipped" -gt 0 ] && echo "test_cli: $skipped check(s) skipped"
echo "test_cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
