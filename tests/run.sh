#!/bin/bash
# tests/run.sh BUILD_DIR... -- run every test program and CLI test script
# against each build (normal, then sanitized), count the PASS/FAIL lines and
# end with "N passed, N failed"; exit 1 on any failure.
# A test program that exits non-zero without a FAIL line counts one failure.
# tests/run.sh --plain BUILD_DIR: that build only, without the once-only
# scripts (the report); `make check`.
cd "$(dirname "$0")/.." || exit 1
once=1
if [ "$1" = --plain ]; then once=0; shift; fi
pass=0; fail=0
log=$(mktemp); trap 'rm -f "$log"' EXIT
run() {  # label command...
    local label=$1; shift
    "$@" >"$log" 2>&1; rc=$?
    p=$(grep -c '^PASS ' "$log"); f=$(grep -c '^FAIL ' "$log")
    grep '^FAIL ' "$log"
    if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
        echo "FAIL $label: exited $rc without a FAIL line; last output:"; tail -5 "$log"; f=1
    fi
    echo "$label: $p passed, $f failed"
    pass=$((pass + p)); fail=$((fail + f))
}
for b in "$@"; do
    for t in "$b"/tests/test_*; do
        [ -x "$t" ] && run "$t" "$t"
    done
    for s in tests/cli_*.sh; do
        [ -f "$s" ] && run "$s:$b" bash "$s" "$b/slewvop"
    done
done
# once, not per build: the report (builds it twice in clean copies)
if [ "$once" = 1 ]; then
    for s in tests/once_*.sh; do
        [ -f "$s" ] && run "$s" bash "$s"
    done
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
