# tests/lib.sh -- helpers for the CLI test scripts (sourced; needs S, the
# slewvop binary, and T, a temporary folder).
ok()  { echo "PASS $1 [$2]"; }
bad() { echo "FAIL $1: $3 [$2]"; }

# expect_error LABEL WANT ARGS...: slewvop ARGS -o $T/out must exit non-zero,
# write one line "slewvop: WANT..." on stderr, nothing on stdout, no $T/out
# and no temporary file beside it.
expect_error() {
    local label=$1 w=$2; shift 2
    rm -f "$T/out"
    "$S" "$@" -o "$T/out" >"$T/so" 2>"$T/se" </dev/null; local rc=$?
    if [ $rc -ne 0 ] && [ ! -s "$T/so" ] && [ ! -e "$T/out" ] && [ "$(wc -l <"$T/se")" = 1 ] \
       && grep -qF -- "slewvop: $w" "$T/se" && ! ls "$T" | grep -q '^out\.tmp'; then
        ok "$label" "error contract"
    else
        bad "$label" "error contract" "rc=$rc stdout=$(wc -c <"$T/so")B out=$([ -e "$T/out" ] && echo yes || echo no) stderr='$(head -3 "$T/se")' want 'slewvop: $w'"
    fi
}
