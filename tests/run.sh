#!/bin/bash
# tests/run.sh BUILD_DIR... -- run every test program and CLI test script
# against each build (normal, then sanitized), count the PASS/FAIL lines and
# end with "N passed, N failed"; exit 1 on any failure.
# A test program that exits non-zero without a FAIL line counts one failure.
# tests/run.sh --plain BUILD_DIR: that build only, without the once-only
# scripts (the report); `make check`.  Within a build the test programs run
# SV_TEST_JOBS (default 2) at a time, then the CLI scripts; the tallies come
# out in the same order whatever the timing.
cd "$(dirname "$0")/.." || exit 1
once=1
if [ "$1" = --plain ]; then once=0; shift; fi
pass=0; fail=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
jobs=${SV_TEST_JOBS:-2}   # parallel test programs or scripts (2 cores)
n=0
count() {  # label log rc: print the FAIL lines and the tally, add them up
    local label=$1 log=$2 rc=$3
    p=$(grep -c '^PASS ' "$log"); f=$(grep -c '^FAIL ' "$log")
    grep '^FAIL ' "$log"
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        echo "FAIL $label: exited $rc without a FAIL line; last output:"; tail -5 "$log"; f=1
    fi
    echo "$label: $p passed, $f failed"
    pass=$((pass + p)); fail=$((fail + f))
}
# phase LABEL=COMMAND...: run them, $jobs at a time, then tally in order
labels=(); cmds=()
queue() { labels+=("$1"); cmds+=("$2"); }
phase() {
    local i first=$n
    for i in "${!cmds[@]}"; do
        while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
        ( eval "${cmds[$i]}" >"$tmp/$((first + i)).log" 2>&1; echo $? >"$tmp/$((first + i)).rc" ) &
    done
    wait
    for i in "${!cmds[@]}"; do
        count "${labels[$i]}" "$tmp/$((first + i)).log" "$(cat "$tmp/$((first + i)).rc")"
    done
    n=$((first + ${#cmds[@]})); labels=(); cmds=()
}
for b in "$@"; do
    # the programs first: a CLI script may read what one writes
    # (build/degenerate/resonance.ini)
    for t in "$b"/tests/test_*; do
        [ -x "$t" ] && queue "$t" "'$t'"
    done
    phase
    for s in tests/cli_*.sh; do
        [ -f "$s" ] && queue "$s:$b" "bash '$s' '$b/slewvop'"
    done
    phase
done
# once, not per build: the report (builds it twice in clean copies)
if [ "$once" = 1 ]; then
    for s in tests/once_*.sh; do
        [ -f "$s" ] && queue "$s" "bash '$s'"
    done
    phase
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
