#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# once_package.sh -- issue 29: the package as a user gets it.  --version,
# CITATION.cff and the newest entry of CHANGELOG.md name one version; `make
# install` into a temporary DESTDIR puts every file in its place; the man
# page renders (man, groff) and names every command and every option of the
# program's tables (read here from `slewvop --help` and cli.c's option table,
# not from the generator); the bash completion completes `slewvop com` to
# `compare`, options and their values; a C program built against the
# installed library through pkg-config reads Case 1 and prints omega_v*,
# checked against `slewvop frequencies --format json`; `make uninstall`
# leaves no file behind.  Needs the package built (make test's build stage).
cd "$(dirname "$0")/.." || exit 1
. tests/lib.sh
S=build/slewvop
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
cmds=$("$S" --help | sed -n '/^commands:/,/^$/s/^  \([a-z][a-z-]*\) .*/\1/p')
opts=$(sed -n '/^static const option options\[\] = {/,/^};/s/^ *{"\(-[^"]*\)",.*/\1/p' src/cli/cli.c)
ncmd=$(echo $cmds | wc -w); nopt=$(echo $opts | wc -w)
plan $((12 + ncmd + nopt))

# ---- the version, in three places
v=$("$S" --version | sed -n 's/^slewvop \([0-9][0-9.]*\) .*/\1/p')
cv=$(sed -n 's/^version: *"\{0,1\}\([0-9][0-9.]*\)"\{0,1\} *$/\1/p' CITATION.cff)
cd=$(sed -n 's/^date-released: *"\{0,1\}\([0-9-]*\)"\{0,1\} *$/\1/p' CITATION.cff)
lv=$(sed -n 's/^## \([0-9][0-9.]*\) -- .*/\1/p' CHANGELOG.md | head -1)
ld=$(sed -n 's/^## [0-9][0-9.]* -- \([0-9-]*\)$/\1/p' CHANGELOG.md | head -1)
[ -n "$v" ] && [ "$v" = "$cv" ] && [ "$v" = "$lv" ] && [ "$cd" = "$ld" ] \
    && ok "one version: --version, CITATION.cff, CHANGELOG.md: $v of $cd" "issue 29.1" \
    || bad "one version" "issue 29.1" "--version '$v', CITATION.cff '$cv' of '$cd', CHANGELOG.md '$lv' of '$ld'"
# newest first: each entry's version and date above the next one's
vs=$(sed -n 's/^## \([0-9][0-9.]*\) -- .*/\1/p' CHANGELOG.md)
ds=$(sed -n 's/^## [0-9][0-9.]* -- \([0-9-]*\)$/\1/p' CHANGELOG.md)
[ "$(echo "$vs" | wc -l)" -ge 2 ] && [ "$vs" = "$(echo "$vs" | sort -rV -u)" ] && [ "$ds" = "$(echo "$ds" | sort -r)" ] \
    && ok "CHANGELOG.md: $(echo "$vs" | wc -l) releases, newest first, one entry each" "issue 29.1" \
    || bad "CHANGELOG.md newest first" "issue 29.1" "versions: $(echo $vs); dates: $(echo $ds)"

# ---- make install into DESTDIR
D=$T/root
if make -s --no-print-directory install DESTDIR="$D" PREFIX=/usr >"$T/install.log" 2>&1; then
    ok "make install DESTDIR=... PREFIX=/usr" "issue 29.3"
else
    bad "make install" "issue 29.3" "$(tail -3 "$T/install.log")"
fi
miss=""
for f in bin/slewvop lib/libslewvop.a lib/pkgconfig/slewvop.pc share/man/man1/slewvop.1 \
         share/bash-completion/completions/slewvop include/slewvop/slewvop.h include/slewvop/closed/butenin.h; do
    [ -s "$D/usr/$f" ] || miss="$miss $f"
done
[ -z "$miss" ] && [ "$("$D/usr/bin/slewvop" --version)" = "$("$S" --version)" ] \
    && ok "installed: the program, library, headers, slewvop.pc, man page, completion" "issue 29.3" \
    || bad "installed files" "issue 29.3" "missing:$miss"

# ---- the man page
if MANWIDTH=100 man --warnings -l "$D/usr/share/man/man1/slewvop.1" >"$T/man.txt" 2>"$T/man.err" && [ ! -s "$T/man.err" ]; then
    ok "man -l slewvop.1 renders without a warning ($(wc -l <"$T/man.txt") lines)" "issue 29.3 man"
else
    bad "man page renders" "issue 29.3 man" "$(head -3 "$T/man.err")"
fi
grep -q "slewvop $v" "$T/man.txt" && ok "the man page names version $v" "issue 29.3 man" \
    || bad "man page version" "issue 29.3 man" "no 'slewvop $v'"
for c in $cmds; do
    # its subsection, with its usage line from its --help
    u=$("$S" "$c" --help | head -1 | sed 's/  */ /g')
    sed 's/  */ /g' "$T/man.txt" | grep -qF -- "$u" && ok "man page: command $c (its usage: ${u:0:50}...)" "issue 29.3 man" \
        || bad "man page: command $c" "issue 29.3 man" "'$u' not in the rendered page"
done
for o in $opts; do
    grep -qE -- "^ +$o( |,|$)" "$T/man.txt" && ok "man page: option $o in OPTIONS" "issue 29.3 man" \
        || bad "man page: option $o" "issue 29.3 man" "no OPTIONS entry"
done

# ---- bash completion (the installed script; COMP_WORDS as bash sets them)
comp() {  # comp WORD...: what completing the last word offers, sorted, one line
    bash -c '. "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _slewvop; printf "%s\n" "${COMPREPLY[@]}" | sort | tr "\n" " "' \
        _ "$D/usr/share/bash-completion/completions/slewvop" "$@"
}
r=$(comp slewvop com)
[ "$r" = "compare " ] && ok "completion: slewvop com -> compare" "issue 29.3 completion" \
    || bad "completion slewvop com" "issue 29.3 completion" "got '$r'"
r=$(comp slewvop "")
want=$(printf '%s\n' $cmds --help --version | sort | tr '\n' ' ')
[ "$r" = "$want" ] && ok "completion: slewvop <TAB> offers the $ncmd commands of --help" "issue 29.3 completion" \
    || bad "completion of the commands" "issue 29.3 completion" "got '$r', want '$want'"
r1=$(comp slewvop solve cases/case1.ini --for); r2=$(comp slewvop solve cases/case1.ini --format "")
r3=$(comp slewvop compare cases/case1.ini --model ""); r4=$(comp slewvop solve cases/cas)
[ "$r1" = "--form --format " ] && [ "$r2" = "cheb json paper tex " ] && [ "$r3" = "consistent derived full paper " ] \
    && [[ " $r4 " == *" cases/case1.ini "* ]] \
    && ok "completion: solve --for -> --form --format; --format -> paper json tex cheb; compare --model -> 4 models; case files" "issue 29.3 completion" \
    || bad "completion of options, values, files" "issue 29.3 completion" "'$r1' | '$r2' | '$r3' | '${r4:0:80}'"

# ---- a C program against the installed library, through pkg-config
export PKG_CONFIG_PATH=$D/usr/lib/pkgconfig PKG_CONFIG_SYSROOT_DIR=$D
flags=$(pkg-config --cflags --libs slewvop 2>"$T/pc.err")
if [ -n "$flags" ] && ${CC:-cc} -std=c11 -Wall -Wextra -Werror tests/package/omega_v.c $flags -o "$T/omega_v" 2>"$T/cc.err"; then
    ok "cc omega_v.c \$(pkg-config --cflags --libs slewvop) (-Wall -Wextra -Werror)" "issue 29.3 library"
else
    bad "build against the installed library" "issue 29.3 library" "pkg-config: $flags $(head -2 "$T/pc.err") $(head -3 "$T/cc.err")"
fi
unset PKG_CONFIG_PATH PKG_CONFIG_SYSROOT_DIR
lib=$("$T/omega_v" cases/case1.ini 2>&1)
json=$("$S" frequencies cases/case1.ini --format json 2>/dev/null)
# the closed form's omega_v* (the program's number, the same computation:
# 1e-12 relative) and the exact equations' linear omega_v after the slew (an
# independent route, the linearisation of (14)-(15): 1e-5 relative; 5.6e-7
# measured for Case 1)
/usr/bin/python3 - "$json" "$lib" >"$T/py.out" 2>&1 <<'EOF'
import json, sys
j = json.loads(sys.argv[1]); lib = [float(x) for x in sys.argv[2].split()]
cf, ex = j["closed_form"]["omega_v"], j["omega_v"]
print("library omega_v* %.12g (program %.12g), exact linear %.12g (program %.12g); %.2g relative to the exact" %
      (lib[0], cf, lib[1], ex, abs(lib[0] - ex) / ex))
sys.exit(0 if abs(lib[0] - cf) <= 1e-12 * cf and abs(lib[1] - ex) <= 1e-12 * ex and abs(lib[0] - ex) <= 1e-5 * ex else 1)
EOF
[ $? -eq 0 ] && ok "Case 1 through the installed library: $(cat "$T/py.out")" "issue 29.3 library" \
    || bad "Case 1 omega_v* through the library" "issue 29.3 library" "$(head -3 "$T/py.out") output '$lib'"

# ---- make uninstall
make -s --no-print-directory uninstall DESTDIR="$D" PREFIX=/usr >"$T/uninstall.log" 2>&1
left=$(find "$D" -type f | sed "s|^$D/||")
[ -z "$left" ] && ok "make uninstall removes every file it installed" "issue 29.3" \
    || bad "make uninstall" "issue 29.3" "left: $(echo $left | cut -c1-200)"
