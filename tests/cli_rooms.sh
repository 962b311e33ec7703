#!/bin/bash
# cli_rooms.sh SLEWVOP -- functions in their rooms (issue 9, "the house"):
# the analytic side (butenin.o) does not call the exact equations, the
# self-checks live in selfcheck.o, the slew averages in slew.o, and the
# solver itself enforces finiteness (no caller needs to).  Read off the
# object files beside the binary with nm.
S=$1
. "$(dirname "$0")/lib.sh"
O=$(dirname "$S")/obj
command -v nm >/dev/null || { bad "nm available" "binutils" "nm not found"; exit 1; }
defines() { nm -g --defined-only "$O/$1.o" 2>/dev/null | awk '{print $3}' | grep -qx "$2"; }
calls()   { nm -u "$O/$1.o" 2>/dev/null | awk '{print $2}' | grep -q "$2"; }

if calls butenin '^sv_eom_\|^sv_model_'; then
    bad "butenin.o does not call the exact equations" "issue 9 rooms" "$(nm -u "$O/butenin.o" | grep 'sv_eom_\|sv_model_' | tr '\n' ' ')"
else ok "butenin.o does not call the exact equations (sv_eom_*, sv_model_*)" "issue 9 rooms"; fi
for f in sv_forcing_residual sv_stiffness_check sv_equilibrium_check; do
    defines selfcheck $f && ! defines butenin $f && ok "$f lives in selfcheck.o" "issue 9 rooms" \
        || bad "$f in selfcheck.o" "issue 9 rooms" "not defined there (or still in butenin.o)"
done
for f in sv_slew_means sv_slew_phase_means; do
    defines slew $f && ! defines butenin $f && ok "$f lives in slew.o" "issue 9 rooms" \
        || bad "$f in slew.o" "issue 9 rooms" "not defined there (or still in butenin.o)"
done
if defines butenin sv_solution_check_finite && ! calls cli '^sv_solution_check_finite$'; then
    ok "finiteness is enforced inside the solver (butenin.o), not by the CLI" "issue 9 rooms"
else bad "finiteness inside the solver" "issue 9 rooms" "sv_solution_check_finite not in butenin.o or still called by cli.o"; fi

# One evaluator of the closed forms (40), (51), (52): form_eval in butenin.c
# serves the printed closed form, the linear solution, f and g on (40), f*
# and g* on (52), the initial amplitudes and the velocity-form start state.
B=$(dirname "$0")/../src/butenin.c
n=$(grep -c 'form_eval(' "$B")
if ! grep -q 'modal_sum\|add_forced\|eval_during\|eval_after' "$B" && [ "$n" -ge 7 ]; then
    ok "one evaluator of the closed forms (form_eval, $((n - 1)) calls)" "issue 9 rooms"
else bad "one evaluator of the closed forms" "issue 9 rooms" "form_eval appears $n times; old evaluators: $(grep -o 'modal_sum\|add_forced\|eval_during\|eval_after' "$B" | sort -u | tr '\n' ' ')"; fi
