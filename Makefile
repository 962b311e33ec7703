# SPDX-License-Identifier: GPL-3.0-or-later
# slewvop -- build, test, report.  `make`, `make check` (fast), `make test` (full), `make report`.
# Every target first runs scripts/deps, which installs what is missing.
#
# GNU conventions: CC, CFLAGS (default -O2 -g), CPPFLAGS, LDFLAGS and LDLIBS are
# the user's; the flags slewvop needs (-std=c11, its include path, GSL) are added
# to them.  -Werror only with `make WERROR=1` (CI sets it).  One short line per
# file or stage; `make V=1` prints the whole command lines.

# make's built-in default CC is cc; slewvop's is gcc (CC=clang, CC=cc, ... on the
# command line or in the environment are taken as given)
ifeq ($(origin CC),default)
CC      := gcc
endif
CFLAGS  ?= -O2 -g
BUILD   := build
WARN    := -std=c11 -Wall -Wextra $(if $(filter 1,$(WERROR)),-Werror)
SAN     := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
SANFLAGS := -O1 -g $(SAN)
# (recursive: scripts/deps may install pkg-config and GSL before the first use)
GSL_CFLAGS = $(shell pkg-config --cflags gsl 2>/dev/null)
GSL_LIBS   = $(shell pkg-config --libs gsl 2>/dev/null || echo -lgsl -lgslcblas)
# what every compile and link takes (the user's flags last: they win)
SV_CPPFLAGS = -Isrc $(GSL_CFLAGS) $(CPPFLAGS)
SV_LIBS     = $(GSL_LIBS) -lm -pthread $(LDLIBS)

# V=1: the command lines; otherwise one line per target ("  CC   build/obj/x.o");
# make -s (the report's sub-makes): neither
ifeq ($(V),1)
Q    :=
say   = @:
else
Q    := @
say   = @$(if $(findstring s,$(firstword -$(MAKEFLAGS))),:,printf '  %-7s %s\n' '$(1)' '$(2)')
endif

# the library: every module but the two programs' main (slewvop's, gendoc's)
LIBSRC  := $(filter-out src/cli/main.c src/cli/gendoc.c,$(wildcard src/*/*.c))
TESTSRC := $(wildcard tests/test_*.c)
LIBOBJ      := $(LIBSRC:src/%.c=$(BUILD)/obj/%.o)
LIBOBJ_SAN  := $(LIBSRC:src/%.c=$(BUILD)/asan/obj/%.o)
TESTS       := $(TESTSRC:tests/%.c=$(BUILD)/tests/%)
TESTS_SAN   := $(TESTSRC:tests/%.c=$(BUILD)/asan/tests/%)
DERIVE      := $(BUILD)/derive/derive.log
TESTHDR     := tests/check.h tests/case_edit.h tests/case_load.h tests/fuzz/targets.c

.PHONY: FORCE all design-figure consistent-order test-programs deps deps-derive deps-report deps-fuzz deps-notebook check test bench report clean fuzz memcheck
.DELETE_ON_ERROR:
.SECONDARY:

all: $(BUILD)/slewvop

# CC=clang...: scripts/deps installs clang too where it is missing
deps:
	@scripts/deps build$(if $(findstring clang,$(notdir $(firstword $(CC)))), clang)
# DEPS_CHECKED=1: an earlier stage of make report has run it (each scripts/deps
# run asks dpkg about every package: about a second under load)
deps-report:
	@$(if $(DEPS_CHECKED),:,scripts/deps report)
deps-derive:
	@scripts/deps derive
deps-fuzz:
	@scripts/deps fuzz
# make test runs the teaching notebook (nbconvert, Matplotlib, NumPy)
deps-notebook:
	@scripts/deps notebook

$(BUILD)/obj/%.o: src/%.c $(wildcard src/*/*.h) | deps
	@mkdir -p $(dir $@)
	$(call say,CC,$@)
	$(Q)$(CC) $(WARN) $(SV_CPPFLAGS) $(CFLAGS) -c $< -o $@
$(BUILD)/asan/obj/%.o: src/%.c $(wildcard src/*/*.h) | deps
	@mkdir -p $(dir $@)
	$(call say,CC-SAN,$@)
	$(Q)$(CC) $(WARN) $(SV_CPPFLAGS) $(SANFLAGS) -c $< -o $@

$(BUILD)/slewvop: $(BUILD)/obj/cli/main.o $(LIBOBJ)
	$(call say,LINK,$@)
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) $^ $(SV_LIBS) -o $@
$(BUILD)/asan/slewvop: $(BUILD)/asan/obj/cli/main.o $(LIBOBJ_SAN)
	$(call say,LINK,$@)
	$(Q)$(CC) $(SANFLAGS) $(LDFLAGS) $^ $(SV_LIBS) -o $@

$(BUILD)/tests/%: tests/%.c $(TESTHDR) $(LIBOBJ)
	@mkdir -p $(dir $@)
	$(call say,TEST,$@)
	$(Q)$(CC) $(WARN) $(SV_CPPFLAGS) $(CFLAGS) $(LDFLAGS) $< $(LIBOBJ) $(SV_LIBS) -o $@
$(BUILD)/asan/tests/%: tests/%.c $(TESTHDR) $(LIBOBJ_SAN)
	@mkdir -p $(dir $@)
	$(call say,TEST-SAN,$@)
	$(Q)$(CC) $(WARN) $(SV_CPPFLAGS) $(SANFLAGS) $(LDFLAGS) $< $(LIBOBJ_SAN) $(SV_LIBS) -o $@

$(BUILD)/bench: tests/bench.c $(LIBOBJ)
	$(call say,LINK,$@)
	$(Q)$(CC) $(WARN) $(SV_CPPFLAGS) $(CFLAGS) $(LDFLAGS) $< $(LIBOBJ) $(SV_LIBS) -o $@

# ---------------------------------------------------------------- package
# make install [PREFIX=/usr/local] [DESTDIR=...], make uninstall: the program,
# its man page and bash completion (generated from the tables by build/gendoc),
# the library libslewvop.a, its headers under include/slewvop/ and slewvop.pc.
PREFIX     ?= /usr/local
BINDIR     ?= $(PREFIX)/bin
LIBDIR     ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
MANDIR     ?= $(PREFIX)/share/man
COMPDIR    ?= $(PREFIX)/share/bash-completion/completions
PCDIR      ?= $(LIBDIR)/pkgconfig
INSTALL    ?= install
AR         ?= ar
# the version (src/base/version.h) and its date (the newest entry of CHANGELOG.md)
VERSION  := $(shell sed -n 's/^\#define SV_VERSION "\(.*\)"/\1/p' src/base/version.h)
RELDATE  := $(shell sed -n 's/^\#\# [0-9][0-9.]* -- //p' CHANGELOG.md | head -1)
# the public headers: include/slewvop/slewvop.h and the module headers it
# reaches, installed in their layer folders (the CLI's and test-only ones not)
PUBHDR   := $(filter-out src/cli/% src/closed/improved_torus_dft.h,$(wildcard src/*/*.h))
PACKAGE  := $(BUILD)/slewvop $(BUILD)/libslewvop.a $(BUILD)/slewvop.1 $(BUILD)/slewvop.bash $(BUILD)/slewvop.pc

.PHONY: package install uninstall
package: $(PACKAGE)

$(BUILD)/libslewvop.a: $(LIBOBJ)
	$(call say,AR,$@)
	$(Q)rm -f $@ && $(AR) rcs $@ $^
$(BUILD)/gendoc: $(BUILD)/obj/cli/gendoc.o $(LIBOBJ)
	$(call say,LINK,$@)
	$(Q)$(CC) $(CFLAGS) $(LDFLAGS) $^ $(SV_LIBS) -o $@
$(BUILD)/slewvop.1: $(BUILD)/gendoc CHANGELOG.md
	$(call say,GEN,$@)
	$(Q)$(BUILD)/gendoc man "$(RELDATE)" > $@.tmp && mv $@.tmp $@
$(BUILD)/slewvop.bash: $(BUILD)/gendoc
	$(call say,GEN,$@)
	$(Q)$(BUILD)/gendoc bash > $@.tmp && mv $@.tmp $@
# PREFIX and LIBDIR are written into it: rewritten when they change
$(BUILD)/slewvop.pc: FORCE
	@mkdir -p $(dir $@)
	@printf '%s\n' 'prefix=$(PREFIX)' 'libdir=$(LIBDIR)' 'includedir=$(INCLUDEDIR)' '' \
	  'Name: slewvop' 'Description: attitude motion of a spacecraft with a slewing appendage (closed form and numerics)' \
	  'Version: $(VERSION)' 'Requires: gsl' \
	  'Cflags: -I$${includedir}/slewvop' 'Libs: -L$${libdir} -lslewvop -lm -pthread' > $@.tmp
	@cmp -s $@.tmp $@ && rm -f $@.tmp || { printf '  %-7s %s\n' GEN $@; mv $@.tmp $@; }

install: $(PACKAGE)
	$(call say,INSTALL,$(DESTDIR)$(PREFIX))
	$(Q)$(INSTALL) -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(PCDIR) $(DESTDIR)$(MANDIR)/man1 \
	  $(DESTDIR)$(COMPDIR) $(addprefix $(DESTDIR)$(INCLUDEDIR)/slewvop/,$(sort $(patsubst src/%/,%,$(dir $(PUBHDR)))))
	$(Q)$(INSTALL) -m 755 $(BUILD)/slewvop $(DESTDIR)$(BINDIR)/slewvop
	$(Q)$(INSTALL) -m 644 $(BUILD)/libslewvop.a $(DESTDIR)$(LIBDIR)/libslewvop.a
	$(Q)$(INSTALL) -m 644 $(BUILD)/slewvop.pc $(DESTDIR)$(PCDIR)/slewvop.pc
	$(Q)$(INSTALL) -m 644 $(BUILD)/slewvop.1 $(DESTDIR)$(MANDIR)/man1/slewvop.1
	$(Q)$(INSTALL) -m 644 $(BUILD)/slewvop.bash $(DESTDIR)$(COMPDIR)/slewvop
	$(Q)$(INSTALL) -m 644 include/slewvop/slewvop.h $(DESTDIR)$(INCLUDEDIR)/slewvop/slewvop.h
	$(Q)for h in $(PUBHDR); do $(INSTALL) -m 644 $$h $(DESTDIR)$(INCLUDEDIR)/slewvop/$${h#src/} || exit 1; done
uninstall:
	$(call say,UNINSTALL,$(DESTDIR)$(PREFIX))
	$(Q)rm -f $(DESTDIR)$(BINDIR)/slewvop $(DESTDIR)$(LIBDIR)/libslewvop.a $(DESTDIR)$(PCDIR)/slewvop.pc \
	  $(DESTDIR)$(MANDIR)/man1/slewvop.1 $(DESTDIR)$(COMPDIR)/slewvop
	$(Q)rm -f $(DESTDIR)$(INCLUDEDIR)/slewvop/slewvop.h $(addprefix $(DESTDIR)$(INCLUDEDIR)/slewvop/,$(PUBHDR:src/%=%))
	$(Q)for d in $(sort $(patsubst src/%/,%,$(dir $(PUBHDR)))); do rmdir $(DESTDIR)$(INCLUDEDIR)/slewvop/$$d 2>/dev/null; done; \
	  rmdir $(DESTDIR)$(INCLUDEDIR)/slewvop 2>/dev/null; :

# $(call timed,STAGE,COMMAND): run COMMAND, then the line "STAGE: N s"
timed = t0=$$(date +%s); $(2) && echo "$(1): $$(( $$(date +%s) - t0 )) s"
# sub-makes build two at a time unless make was given its own -j
SUBMAKE = $(MAKE) --no-print-directory $(if $(findstring jobserver,$(MAKEFLAGS)),,-j2)

# make check: the plain suite (no sanitizers, no report, no SymPy derivation:
# test_derive runs when make test has left build/derive/ up to date) for
# everyday work; ends "N passed, N failed".
check:
	@$(call timed,check: build,$(SUBMAKE) $(PACKAGE) test-programs)
	@tests/run.sh --plain $(BUILD)
test-programs: $(TESTS)
	@:

# make test: the whole suite, then again under ASan/UBSan; ends "N passed, N failed".
# Stages: the plain build (with the package: library, man page, completion), the
# sanitized build, the SymPy derivation, the tests (the Python package's among
# them, tests/cli_python.sh; the notebook, tests/once_notebook.sh).
test: deps-report deps-notebook
	@$(call timed,test: build,$(SUBMAKE) $(PACKAGE) $(TESTS))
	@$(call timed,test: build (ASan/UBSan),$(SUBMAKE) $(BUILD)/asan/slewvop $(TESTS_SAN))
	@$(call timed,test: derive,$(SUBMAKE) $(DERIVE))
	@tests/run.sh $(BUILD) $(BUILD)/asan

# derive/: the SymPy derivation of the stated model (issue 11).  Its log holds
# PASS/FAIL lines (tests/once_derive.sh counts them); its rhs_*.tsv feed
# tests/test_derive.c.  A crash leaves a log without the summary line.
# derive/rhs_table.tsv is committed (tests/test_derive_table.c reads it in
# make check): derive.py writes it again here and fails when it differs.
$(DERIVE): derive/derive.py derive/expected_comparison.txt derive/rhs_table.tsv | deps-derive
	@mkdir -p $(dir $@)
	@echo "derive/derive.py (SymPy; about 30 s of CPU)"
	@/usr/bin/python3 derive/derive.py --out $(dir $@) > $@.tmp 2>$(dir $@)stages.log || true
	@mv $@.tmp $@

bench: $(BUILD)/bench $(BUILD)/slewvop
	@$(BUILD)/bench | tee $(BUILD)/bench.txt
	@/usr/bin/python3 scripts/bench_scipy.py cases/case1.ini $$(sed -n 's/^case1-rk8pd-ms //p' $(BUILD)/bench.txt)

# ---------------------------------------------------------------- report
# Every number and figure of report.pdf is computed here, from the case files.
R       := $(BUILD)/report
SV      := $(BUILD)/slewvop
CASES   := 1 2 3 4 5 6 7 8
PCASES  := 1 2 3 4
CASEPAIRS := 12 34 56 78
# the scripts are standard library: Debian's python3 (a pyenv shim on PATH costs
# about a second a call, and the report calls Python some 45 times)
PY      := $(shell test -x /usr/bin/python3 && echo /usr/bin/python3 || command -v python3)
# the PDF's dates: the last commit's time, so that a rebuild gives the same bytes
EPOCH   := $(shell git log -1 --format=%ct 2>/dev/null || echo 1767225600)
TEXENV  := SOURCE_DATE_EPOCH=$(EPOCH) FORCE_SOURCE_DATE=1 TZ=UTC
# cairo writes the current time into each figure PDF: replace it, same length
NORMPDF  = LC_ALL=C perl -pi -e 's/\(D:\d{14}/(D:19700101000000/g' $(1)

FIGS   := $(CASEPAIRS:%=$(R)/fig/cases%.tex) $(R)/fig/orbit.tex $(R)/fig/errors.tex $(R)/fig/validity.tex \
          $(R)/fig/workprec.tex $(R)/fig/warmup.tex $(R)/fig/modes.tex $(R)/fig/slew.tex $(R)/fig/freqs.tex \
          $(R)/fig/spacecraft.tex
FRAGS  := $(CASES:%=$(R)/tex/solve%.tex) $(CASES:%=$(R)/tex/acc%.tex) $(PCASES:%=$(R)/tex/check%.tex) $(R)/tex/checksummary.tex \
          $(R)/tex/accuracy.tex $(R)/tex/errata.tex $(R)/tex/versions.tex $(R)/tex/trace1.tex \
          $(R)/tex/exact1.tex $(R)/tex/exactcheck1.tex $(R)/tex/flips1.tex $(R)/tex/derivsummary.tex \
          $(R)/tex/claimsnum.tex $(R)/tex/budget.tex $(R)/tex/improvedacc.tex \
          $(R)/tex/provenance.tex $(R)/tex/verdict.tex $(R)/tex/matrix.tex $(R)/tex/warmup.tex \
          $(foreach k,1 2 3 4 5,$(R)/tex/exercise$(k).tex)
# issue 10 (report/forensics.tex): the beta1 scan figure and its numbers
FIGS   += $(R)/fig/scan.tex
FRAGS  += $(R)/tex/forensics.tex
# the measured warning rule (report/warnings.tex): sweep --random
FRAGS  += $(R)/tex/warnrate.tex
# 400 spacecraft per model and seed (2000 until issue 20: 70 % of the report's
# CPU; issue 16: every model on its own equations, two seeds); the table
# states the 95 % Clopper-Pearson interval of each rate
WARN_N := 400
WARN_SEEDS := 1 2
WARN_MODELS := paper derived full
WARN_TSV := $(foreach m,$(WARN_MODELS),$(foreach s,$(WARN_SEEDS),$(R)/data/random_$(m)_$(s).tsv))
# issue 18.5: the corrected (slow) form, --model derived --form improved, on
# seed 1 only (one more sweep of 400: about 7-13 s of CPU; the report is over
# its time budget); seeds 1-4 measured in src/studies/validity.h, seed 7 (200) in
# tests/slow_warnings.sh
WARN_IMPROVED_SEEDS := 1
WARN_TSV += $(foreach s,$(WARN_IMPROVED_SEEDS),$(R)/data/randimproved_$(s).tsv)
# issue 18 (report/corrected.tex): the corrected Section 6 -- Cases 1-8, the
# printed forms beside the corrected ones, 200 realistic random spacecraft
# (scripts/corrected_random.py --realistic, over one orbit and 1/12 orbit)
FRAGS  += $(R)/tex/corrected.tex $(R)/tex/correctedforms.tex $(R)/tex/correctedrandom.tex $(R)/tex/correctedrandomT.tex
FIGS   += $(R)/fig/corrected.tex
CORR_N := 200
# the errata counted by source (the abstract, the verdict, the article's errata table)
FRAGS  += $(R)/tex/errsource.tex
# the texts: report.tex (the article) and notes.tex (the companion) order the
# sections of report/*.tex
REPORTTEX := report.tex notes.tex $(wildcard report/*.tex)

# make report: one progress line per stage (the sub-makes run silent; a
# failing command still prints its error).  Two jobs unless -j is given.
RJ = $(if $(filter -j%,$(MAKEFLAGS)),,-j2)
# stage 2 starts the longest jobs first (make -j takes its goals in order), so
# that the short ones fill the other job slot to the end instead of one long
# job running alone last: the random-spacecraft sweeps (two threads each), the
# corrected section's random spacecraft, the claims' random spacecraft, the
# model and consistent-model tables (issue 20: the critical path)
LONGFIRST = $(WARN_TSV) $(R)/tex/correctedrandom.tex $(R)/tex/correctedrandomT.tex $(CL)/random.tsv \
            $(R)/tex/models.tex $(R)/tex/consistent.tex $(R)/data/consistmap.tsv $(R)/tex/corrected.tex
report:
	@echo "report: 1/4 the program (build/slewvop)"
	@$(MAKE) -s --no-print-directory $(RJ) $(SV) deps-report
	@echo "report: 2/4 numbers and tables (slewvop runs, scripts/*.py; the random-spacecraft sweeps are the longest)"
	@$(MAKE) -s --no-print-directory $(RJ) DEPS_CHECKED=1 $(LONGFIRST) $(FRAGS)
	@echo "report: 3/4 figures (gnuplot)"
	@$(MAKE) -s --no-print-directory $(RJ) DEPS_CHECKED=1 $(FIGS)
	@echo "report: 4/4 the PDFs (latexmk, pdfLaTeX until the labels settle)"
	@$(MAKE) -s --no-print-directory $(RJ) DEPS_CHECKED=1 report.pdf notes.pdf
	@echo "report: report.pdf, $$(pdfinfo report.pdf 2>/dev/null | sed -n 's/^Pages: *//p') pages; notes.pdf, $$(pdfinfo notes.pdf 2>/dev/null | sed -n 's/^Pages: *//p') pages"

$(R)/data/case%.tsv: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) compare $< --format tsv --points 1201 -o $@ 2>/dev/null
$(R)/data/orbit%.tsv: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) compare $< --format tsv --to orbit --points 4001 -o $@ 2>/dev/null
$(R)/data/compare%.json: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) compare $< --format json --points 2001 -o $@ 2>/dev/null
$(R)/data/check%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --radians paper -o $@
$(R)/data/derivcheck%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --radians paper --start derivative -o $@ || true
$(R)/tex/derivsummary.tex: $(PCASES:%=$(R)/data/derivcheck%.tsv) scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py checksummary $(PCASES:%=$(R)/data/derivcheck%.tsv) > $@.tmp && mv $@.tmp $@
$(R)/data/exactcheck%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --radians exact -o $@ || true

$(R)/tex/solve%.tex: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) solve $< --format tex -o $@ 2>/dev/null
# issue 20: the cases as columns of one table, and each case's closed forms alone
FRAGS += $(R)/tex/casetable_during.tex $(R)/tex/casetable_after.tex $(CASES:%=$(R)/tex/forms%.tex)
$(R)/tex/casetable_%.tex: $(CASES:%=$(R)/data/solve%.json) $(CASES:%=$(R)/data/compare%.json) \
    $(PCASES:%=$(R)/data/check%.tsv) $(CASES:%=$(R)/data/claims/cmp_paper_orbit%.json) scripts/case_table.py
	@mkdir -p $(dir $@)
	$(PY) scripts/case_table.py $(R) $* > $@.tmp && mv $@.tmp $@
$(R)/tex/forms%.tex: $(R)/tex/solve%.tex
	sed -n '/^\\noindent During slewing:/,$$p' $< > $@.tmp && mv $@.tmp $@
FRAGS += $(R)/tex/exactforms1.tex
$(R)/tex/exactforms%.tex: $(R)/tex/exact%.tex
	sed -n '/^\\noindent During slewing:/,$$p' $< > $@.tmp && mv $@.tmp $@
$(R)/tex/exact%.tex: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) solve $< --format tex --radians exact -o $@ 2>/dev/null
$(R)/tex/exercise%.tex: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) trace $< --exercise $* --format tex -o $@ 2>/dev/null
$(R)/tex/trace%.tex: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) trace $< --explain --format tex -o $@
$(R)/tex/check%.tex: $(R)/data/check%.tsv scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py check $< > $@.tmp && mv $@.tmp $@
$(R)/tex/flips%.tex: $(R)/data/check%.tsv $(R)/data/exactcheck%.tsv scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py flips $(R)/data/check$*.tsv $(R)/data/exactcheck$*.tsv > $@.tmp && mv $@.tmp $@
$(R)/tex/exactcheck%.tex: $(R)/data/exactcheck%.tsv scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py checksummary $< > $@.tmp && mv $@.tmp $@
$(R)/tex/checksummary.tex: $(PCASES:%=$(R)/data/check%.tsv) scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py checksummary $(PCASES:%=$(R)/data/check%.tsv) > $@.tmp && mv $@.tmp $@
$(R)/tex/accuracy.tex: $(CASES:%=$(R)/data/compare%.json) scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py accuracy $(CASES:%=$(R)/data/compare%.json) > $@.tmp && mv $@.tmp $@
$(R)/tex/acc%.tex: $(R)/data/compare%.json scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py accline $< > $@.tmp && mv $@.tmp $@
# by how much our during-slew rates win (ledger row U1): the pitch errors test_errata measures
FRAGS += $(R)/tex/u1win.tex
$(R)/tex/u1win.tex: $(BUILD)/tests/test_errata scripts/report_tables.py
	@mkdir -p $(R)/data
	$(BUILD)/tests/test_errata > $(R)/data/test_errata.txt 2>&1 || true
	$(PY) scripts/report_tables.py u1win $(R)/data/test_errata.txt > $@.tmp && mv $@.tmp $@
$(R)/tex/errsource.tex: paper/errata.tsv scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py errsource $< > $@.tmp && mv $@.tmp $@
$(R)/tex/errata.tex: paper/errata.tsv report/errata_math.tsv scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py errata $< report/errata_math.tsv > $@.tmp && mv $@.tmp $@
# the same command as acheck%.tsv (--radians paper is the default): its table, copied
$(R)/data/checkauthors%.tsv: $(R)/data/acheck%.tsv
	cp $< $@
$(R)/tex/verdict.tex: $(PCASES:%=$(R)/data/check%.tsv) $(PCASES:%=$(R)/data/checkauthors%.tsv) scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py verdict $(PCASES:%=$(R)/data/check%.tsv) -- $(PCASES:%=$(R)/data/checkauthors%.tsv) > $@.tmp && mv $@.tmp $@
$(R)/tex/matrix.tex: $(PCASES:%=$(R)/data/check%.tsv) scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py matrix $(PCASES:%=$(R)/data/check%.tsv) > $@.tmp && mv $@.tmp $@
# the commit and its date, from git (a copy without .git says so); rewritten
# only when they change, so that make does not rebuild the PDF for nothing
$(R)/tex/provenance.tex: FORCE
	@mkdir -p $(dir $@)
	@{ c=$$(git rev-parse --short=12 HEAD 2>/dev/null) || c=""; \
	  if [ -n "$$c" ]; then git diff --quiet HEAD -- 2>/dev/null || c="$$c+changes"; \
	    d=$$(TZ=UTC git log -1 --date=format-local:'%Y-%m-%d %H:%M UTC' --format=%cd); \
	  else c="(not a git checkout)"; d="date unknown"; fi; \
	  printf '%% generated by make from git\n\\def\\gitcommit{\\texttt{%s}}\\def\\gitdate{%s}\n' "$$c" "$$d"; } > $@.tmp
	@cmp -s $@.tmp $@ && rm -f $@.tmp || mv $@.tmp $@
FORCE:
$(R)/tex/versions.tex: scripts/report_tables.py | deps-report
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py versions > $@.tmp && mv $@.tmp $@

# the paper's Figs. 3-10, two cases a figure: casesAB.tex for the pairs 12 34 56 78
$(R)/fig/cases%.tex: $(CASES:%=$(R)/data/case%.tsv) $(CASES:%=$(R)/data/slew%.txt) figures/case.gp | deps-report
	@mkdir -p $(dir $@)
	a=$$(echo $* | cut -c1); b=$$(echo $* | cut -c2); \
	gnuplot -e "da='$(R)/data/case$$a.tsv'; db='$(R)/data/case$$b.tsv'; ka=$$a; kb=$$b; dta=$$(cat $(R)/data/slew$$a.txt); dtb=$$(cat $(R)/data/slew$$b.txt); out='$@'" figures/case.gp
	$(call NORMPDF,$(@:.tex=.pdf))
$(R)/fig/orbit.tex: $(PCASES:%=$(R)/data/orbit%.tsv) $(PCASES:%=$(R)/data/slew%.txt) figures/orbit.gp | deps-report
	@mkdir -p $(dir $@)
	gnuplot -e "dir='$(R)/data'; out='$@'" figures/orbit.gp
	$(call NORMPDF,$(@:.tex=.pdf))
$(R)/data/slew%.txt: $(R)/data/solve%.json
	sed -n 's/.*"delta_theta": \([0-9.e-]*\).*/\1/p' $< | head -1 | awk '{printf "%.6f\n", $$1*180/3.141592653589793}' > $@.tmp && mv $@.tmp $@
$(R)/fig/errors.tex: $(CASES:%=$(R)/data/case%.tsv) $(CASES:%=$(R)/data/slew%.txt) figures/errors.gp | deps-report
	@mkdir -p $(dir $@)
	gnuplot -e "dir='$(R)/data'; out='$@'" figures/errors.gp
	$(call NORMPDF,$(@:.tex=.pdf))

$(R)/data/sweep_rv.tsv: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) sweep $< --vary delta_theta=4deg:12deg:33 --vary r_v=30:150:25 -o $@
$(R)/data/sweep_el.tsv: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) sweep $< --vary delta_theta=4deg:12deg:33 --vary length_ratio=1.5:6:19 -o $@
# ---- the paper's claims (issue 12): report/claims.tex
CL := $(R)/data/claims
$(CL)/budget%.json: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) budget $< --to orbit --format json -o $@ 2>/dev/null
$(CL)/cmp_paper_twelfth%.json: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) compare $< --format json --to twelfth -o $@ 2>/dev/null
$(CL)/cmp_paper_orbit%.json: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) compare $< --format json --to orbit -o $@ 2>/dev/null
$(CL)/cmp_improved_twelfth%.json: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) compare $< --format json --to twelfth --form improved -o $@ 2>/dev/null
$(CL)/cmp_improved_orbit%.json: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) compare $< --format json --to orbit --form improved -o $@ 2>/dev/null
$(CL)/trunc%.tsv: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) integrate $< --model full --modes 2 --to twelfth --points 2001 -o $@
$(CL)/model_paper%.tsv: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) integrate $< --to orbit --points 2001 -o $@
$(CL)/model_derived%.tsv: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) integrate $< --model derived --to orbit --points 2001 -o $@
$(CL)/sweep_rv.tsv: $(R)/data/sweep_rv.tsv
	@mkdir -p $(dir $@)
	cp $< $@
$(CL)/sweep_el.tsv: $(R)/data/sweep_el.tsv
	@mkdir -p $(dir $@)
	cp $< $@
$(CL)/sweep_rv_improved.tsv: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) sweep $< --vary delta_theta=4deg:12deg:33 --vary r_v=30:150:25 --form improved -o $@
$(CL)/sweep_el_improved.tsv: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) sweep $< --vary delta_theta=4deg:12deg:33 --vary length_ratio=1.5:6:19 --form improved -o $@
$(CL)/sweep_eps.tsv: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) sweep $< --vary epsilon=0.005:0.2:9 -o $@
$(CL)/sweep_eps_improved.tsv: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) sweep $< --vary epsilon=0.005:0.2:9 --form improved -o $@
$(CL)/random.tsv: scripts/claims_random.py $(SV)
	@mkdir -p $(dir $@)
	$(PY) scripts/claims_random.py $(SV) 200 12 $(CL)/random > $@.tmp && mv $@.tmp $@
CLDATA := $(foreach k,$(CASES),$(CL)/budget$(k).json $(CL)/cmp_paper_twelfth$(k).json $(CL)/cmp_paper_orbit$(k).json \
            $(CL)/cmp_improved_twelfth$(k).json $(CL)/cmp_improved_orbit$(k).json $(CL)/trunc$(k).tsv \
            $(CL)/model_paper$(k).tsv $(CL)/model_derived$(k).tsv) \
          $(CL)/sweep_rv.tsv $(CL)/sweep_el.tsv $(CL)/sweep_rv_improved.tsv $(CL)/sweep_el_improved.tsv \
          $(CL)/sweep_eps.tsv $(CL)/sweep_eps_improved.tsv $(CL)/random.tsv
$(R)/tex/claimsnum.tex: $(CLDATA) scripts/claims_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/claims_tables.py numbers $(CL) > $@.tmp && mv $@.tmp $@
$(R)/tex/budget.tex: $(CASES:%=$(CL)/budget%.json) scripts/claims_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/claims_tables.py budget $(CASES:%=$(CL)/budget%.json) > $@.tmp && mv $@.tmp $@
$(R)/tex/improvedacc.tex: $(CLDATA) scripts/claims_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/claims_tables.py improved $(CL) > $@.tmp && mv $@.tmp $@

# ---- the paper's claims as data (issue 20): paper/claims.tsv -> every verdict word of the report
FRAGS += $(R)/tex/claimsverdicts.tex
$(CL)/trace1.txt: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) trace $< --explain -o $@
# issue 30.4: the measures of Z2 (the box of the cases), K3, K5, K11 (responses from rest), S3
# (after-slew amplitude drift), P1, P2 (the printed forms against (12)-(15)), C8c (Case 8's growth)
$(CL)/random_box.tsv: scripts/claims_random.py $(SV)
	@mkdir -p $(dir $@)
	$(PY) scripts/claims_random.py $(SV) 200 12 $(CL)/random_box --box > $@.tmp && mv $@.tmp $@
$(CL)/response.tsv: scripts/claims_response.py cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(PY) scripts/claims_response.py slew $(SV) $(CL)/response > $@.tmp && mv $@.tmp $@
$(CL)/drift.tsv: scripts/claims_response.py $(CASES:%=$(R)/data/solve%.json) $(CASES:%=$(CL)/model_paper%.tsv)
	@mkdir -p $(dir $@)
	$(PY) scripts/claims_response.py drift $(R) > $@.tmp && mv $@.tmp $@
$(CL)/printed.tsv: scripts/claims_printed.py scripts/corrected_section.py $(PCASES:%=paper/case%.printed) \
    $(PCASES:%=$(R)/data/case%.tsv) $(PCASES:%=$(R)/data/orbit%.tsv) $(PCASES:%=$(R)/data/solve%.json) \
    $(foreach k,$(PCASES),$(CL)/cmp_paper_twelfth$(k).json $(CL)/cmp_paper_orbit$(k).json)
	@mkdir -p $(dir $@)
	$(PY) scripts/claims_printed.py $(R) > $@.tmp && mv $@.tmp $@
$(CL)/growth8.tsv: cases/case8.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) compare $< --format tsv --to orbit -o $@ 2>/dev/null
CLMEAS := $(CL)/random_box.tsv $(CL)/response.tsv $(CL)/drift.tsv $(CL)/printed.tsv $(CL)/growth8.tsv
FRAGS += $(R)/tex/claimsmeas.tex
$(R)/tex/claimsmeas.tex: $(CLMEAS) $(CL)/cmp_paper_twelfth8.json $(CL)/cmp_paper_orbit8.json scripts/claims_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/claims_tables.py measures $(CL) > $@.tmp && mv $@.tmp $@
$(R)/tex/claimsverdicts.tex: paper/claims.tsv scripts/claims_verdicts.py $(CLDATA) $(CLMEAS) $(CL)/trace1.txt \
    $(R)/tex/claimsnum.tex $(R)/tex/warnrate.tex $(CASES:%=$(R)/data/solve%.json) $(PCASES:%=$(R)/data/orbit%.tsv)
	@mkdir -p $(dir $@)
	$(PY) scripts/claims_verdicts.py tex paper/claims.tsv $(R) > $@.tmp && mv $@.tmp $@

FRAGS += $(R)/tex/improvedjump.tex
$(R)/tex/improvedjump.tex: $(CASES:%=$(R)/data/solve%.json) $(CASES:%=$(CL)/cmp_improved_twelfth%.json) scripts/improved_jump.py $(SV)
	@mkdir -p $(dir $@)
	$(PY) scripts/improved_jump.py $(SV) $(R) > $@.tmp && mv $@.tmp $@

$(R)/data/marks.tsv: $(CASES:%=cases/case%.ini) scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py casemarks $(CASES:%=cases/case%.ini) > $@.tmp && mv $@.tmp $@
# random_MODEL_SEED.tsv: sweep --random with that model and seed
$(R)/data/random_%.tsv: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) sweep $< --random $(WARN_N) --seed $(lastword $(subst _, ,$*)) --model $(firstword $(subst _, ,$*)) -j 2 -o $@
# randimproved_SEED.tsv: the same with the corrected form
$(R)/data/randimproved_%.tsv: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) sweep $< --random $(WARN_N) --seed $* --model derived --form improved -j 2 -o $@
$(R)/tex/warnrate.tex: $(WARN_TSV) scripts/warnings_table.py
	@mkdir -p $(dir $@)
	$(PY) scripts/warnings_table.py $(WARN_TSV) > $@.tmp && mv $@.tmp $@
$(R)/data/workprec.tsv: cases/case1.ini $(SV) scripts/workprec.py
	@mkdir -p $(dir $@)
	$(PY) scripts/workprec.py $(SV) $< > $@.tmp && mv $@.tmp $@
$(R)/data/marks_%.tsv: $(CASES:%=$(R)/data/solve%.json) $(CASES:%=$(R)/data/compare%.json) scripts/case_pictures.py
	@mkdir -p $(dir $@)
	$(PY) scripts/case_pictures.py marks $* $(CASES:%=$(R)/data/solve%.json) -- $(CASES:%=$(R)/data/compare%.json) > $@.tmp && mv $@.tmp $@
$(R)/data/resonance.tsv: cases/case1.ini $(SV) scripts/case_pictures.py
	@mkdir -p $(dir $@)
	$(PY) scripts/case_pictures.py resonance $(SV) $< > $@.tmp && mv $@.tmp $@
$(R)/fig/validity.tex: $(R)/data/sweep_rv.tsv $(R)/data/sweep_el.tsv $(R)/data/marks_rv.tsv $(R)/data/marks_el.tsv $(R)/data/resonance.tsv figures/validity.gp | deps-report
	@mkdir -p $(dir $@)
	gnuplot -e "rv='$(R)/data/sweep_rv.tsv'; el='$(R)/data/sweep_el.tsv'; mrv='$(R)/data/marks_rv.tsv'; mel='$(R)/data/marks_el.tsv'; res='$(R)/data/resonance.tsv'; out='$@'" figures/validity.gp
	$(call NORMPDF,$(@:.tex=.pdf))
# the pictures of the method (Section 5): Case 1's free modes, slew profile; all cases' frequencies
$(R)/data/solve%.json: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) solve $< --format json -o $@ 2>/dev/null
$(R)/data/slewspan%.tsv: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) compare $< --to slew --points 801 --format tsv -o $@ 2>/dev/null
$(R)/data/modes1.tsv: $(R)/data/solve1.json $(R)/data/slewspan1.tsv scripts/case_pictures.py
	@mkdir -p $(dir $@)
	$(PY) scripts/case_pictures.py modal $^ > $@.tmp && mv $@.tmp $@
$(R)/data/slewprofile1.tsv: $(R)/data/solve1.json scripts/case_pictures.py
	@mkdir -p $(dir $@)
	$(PY) scripts/case_pictures.py slew $< > $@.tmp && mv $@.tmp $@
$(R)/data/freqs.tsv: $(CASES:%=$(R)/data/solve%.json) scripts/case_pictures.py
	@mkdir -p $(dir $@)
	$(PY) scripts/case_pictures.py freqs $(CASES:%=$(R)/data/solve%.json) > $@.tmp && mv $@.tmp $@
# make design-figure: the quiet-slew figure of cases/boom.ini (issue 28): the
# data (scripts/design_figure.py: design's dense scan, the numerics' points,
# the notches against whole vibration periods, macros) and the cairolatex
# figure from figures/design.gp, in build/design/
design-figure: $(BUILD)/design/design.tex
$(BUILD)/design/design_curve.tsv: $(BUILD)/slewvop cases/boom.ini scripts/design_figure.py
	@mkdir -p $(dir $@)
	$(PY) scripts/design_figure.py $(BUILD)/slewvop cases/boom.ini $(BUILD)/design
$(BUILD)/design/design.tex: $(BUILD)/design/design_curve.tsv figures/design.gp | deps-report
	gnuplot -e "dir='$(BUILD)/design'; out='$@'" figures/design.gp
# the same figure in notes.pdf (report/design.tex, issue 28 item 8), cheap: 20-50 s,
# 301 closed-form rows and 11 numerics points (about 2 s of CPU); the caption's
# numbers (notch spacing, periods, offsets) are the script's design_macros.tex
FIGS  += $(R)/fig/design.tex
FRAGS += $(R)/tex/design.tex
$(R)/design/design_curve.tsv: $(SV) cases/boom.ini scripts/design_figure.py
	@mkdir -p $(dir $@)
	$(PY) scripts/design_figure.py $(SV) cases/boom.ini $(R)/design > /dev/null
$(R)/tex/design.tex: $(R)/design/design_curve.tsv
	@mkdir -p $(dir $@)
	cp $(R)/design/design_macros.tex $@
$(R)/fig/design.tex: $(R)/design/design_curve.tsv figures/design.gp | deps-report
	@mkdir -p $(dir $@)
	gnuplot -e "dir='$(R)/design'; out='$@'" figures/design.gp
	$(call NORMPDF,$(@:.tex=.pdf))

# make consistent-order: the measured order of the consistent closed form
# (issue 27 item 4; report/consistent_order.txt states what it shows)
consistent-order: $(BUILD)/consistent_order.tsv
$(BUILD)/consistent_order.tsv: $(BUILD)/slewvop cases/case1.ini scripts/consistent_order.py
	@mkdir -p $(dir $@)
	$(PY) scripts/consistent_order.py $(BUILD)/slewvop > $@.tmp && mv $@.tmp $@

# a figure from one data file: $(call gpfig,SCRIPT[,; more=gnuplot settings])
define gpfig
	@mkdir -p $(dir $@)
	gnuplot -e "data='$<'; out='$@'$(2)" $(1)
	$(call NORMPDF,$(@:.tex=.pdf))
endef
$(R)/fig/modes.tex: $(R)/data/modes1.tsv figures/modes.gp | deps-report
	$(call gpfig,figures/modes.gp)
$(R)/fig/slew.tex: $(R)/data/slewprofile1.tsv figures/slew.gp | deps-report
	$(call gpfig,figures/slew.gp,; dt=10)
$(R)/fig/freqs.tex: $(R)/data/freqs.tsv figures/freqs.gp | deps-report
	$(call gpfig,figures/freqs.gp)
$(R)/fig/spacecraft.tex: figures/spacecraft.gp | deps-report
	@mkdir -p $(dir $@)
	gnuplot -e "out='$@'" figures/spacecraft.gp
	$(call NORMPDF,$(@:.tex=.pdf))
$(R)/data/warmup.tsv: $(SV)
	@mkdir -p $(dir $@)
	$(SV) warmup -o $@
$(R)/data/warmup.json: $(SV)
	@mkdir -p $(dir $@)
	$(SV) warmup --format json -o $@
$(R)/tex/warmup.tex: $(R)/data/warmup.json scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py warmup $< > $@.tmp && mv $@.tmp $@
# the derivation exercise on the warm-up: another oscillator (report/exercises.tex, Exercise 6)
WARMUPEX := --omega 2 --mu 0.5 --beta 2 --x0 0.5 --v0 0.6
FRAGS += $(R)/tex/warmupex.tex $(R)/tex/exercise5case8.tex
$(R)/data/warmupex.json: $(SV)
	@mkdir -p $(dir $@)
	$(SV) warmup $(WARMUPEX) --format json -o $@
$(R)/tex/warmupex.tex: $(R)/data/warmupex.json scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py warmupex $< > $@.tmp && mv $@.tmp $@
# Case 8's answer to Exercise 5 without its question (printed once, with Case 1's answer)
$(R)/tex/exercise5case8.tex: cases/case8.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) trace $< --exercise 5 --format tex 2>/dev/null | grep -v '^\\emph{Question' > $@.tmp && mv $@.tmp $@
$(R)/fig/warmup.tex: $(R)/data/warmup.tsv figures/warmup.gp | deps-report
	$(call gpfig,figures/warmup.gp)
# the picture of averaging (notes.pdf, the warm-up): the osculating A, gamma of the
# numerical solution against the method's lines, the warm-up and Case 1 (issue 30)
FIGS += $(R)/fig/osculating.tex
$(R)/data/slewint1.tsv: cases/case1.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) integrate $< --to slew --points 801 -o $@ 2>/dev/null
$(R)/data/osc_warmup.tsv: $(R)/data/warmup.json $(R)/data/warmup.tsv scripts/case_pictures.py
	$(PY) scripts/case_pictures.py osc_warmup $(R)/data/warmup.json $(R)/data/warmup.tsv > $@.tmp && mv $@.tmp $@
$(R)/data/osc_case1.tsv: $(R)/data/solve1.json $(R)/data/slewint1.tsv scripts/case_pictures.py
	$(PY) scripts/case_pictures.py osc_case $(R)/data/solve1.json $(R)/data/slewint1.tsv > $@.tmp && mv $@.tmp $@
$(R)/fig/osculating.tex: $(R)/data/osc_warmup.tsv $(R)/data/osc_case1.tsv figures/osculating.gp | deps-report
	@mkdir -p $(dir $@)
	gnuplot -e "wu='$(R)/data/osc_warmup.tsv'; c1='$(R)/data/osc_case1.tsv'; out='$@'" figures/osculating.gp
	$(call NORMPDF,$(@:.tex=.pdf))
$(R)/fig/workprec.tex: $(R)/data/workprec.tsv figures/workprec.gp | deps-report
	$(call gpfig,figures/workprec.gp)

# report/model.tex: the printed, derived and full models compared (issue 11 section 4)
# report/consistent.tex: the consistent model (foreshortening) on Cases 1-8 and its validity map
# over slew rate x r_v (issue 19; an 11 x 11 grid, 363 integrations, about 5 s of CPU)
FRAGS += $(R)/tex/models.tex $(R)/tex/consistent.tex $(R)/tex/consistmap.tex
FIGS  += $(R)/fig/consistmap.tex
# both tables from one run (issue 20): the derived and full integrations and frequencies of
# Cases 1-8 that model_table.py and consistent_study.py each made are made once
$(R)/tex/models.tex $(R)/tex/consistent.tex &: $(CASES:%=cases/case%.ini) $(SV) scripts/consistent_study.py scripts/model_table.py
	@mkdir -p $(R)/tex
	$(PY) scripts/consistent_study.py $(SV) cases --models-tex $(R)/tex/models.tex.tmp $(CASES:%=cases/case%.ini) \
	  > $(R)/tex/consistent.tex.tmp && mv $(R)/tex/models.tex.tmp $(R)/tex/models.tex && mv $(R)/tex/consistent.tex.tmp $(R)/tex/consistent.tex
$(R)/data/consistmap.tsv: cases/case1.ini $(SV) scripts/consistent_study.py scripts/model_table.py
	@mkdir -p $(dir $@)
	$(PY) scripts/consistent_study.py $(SV) map $< > $@.tmp && mv $@.tmp $@
$(R)/tex/consistmap.tex: $(R)/data/consistmap.tsv scripts/consistent_study.py
	@mkdir -p $(dir $@)
	$(PY) scripts/consistent_study.py maptex $< > $@.tmp && mv $@.tmp $@
$(R)/fig/consistmap.tex: $(R)/data/consistmap.tsv figures/consistmap.gp | deps-report
	$(call gpfig,figures/consistmap.gp,; thr=$$(sed -n 's/^# threshold //p' $<))
# issue 27 item 7: every closed form against the consistent numerics, Cases 1-8, both spans
# (10 compare runs of the eight cases, about 1 s of CPU)
FRAGS += $(R)/tex/consistforms.tex
$(R)/tex/consistforms.tex: $(CASES:%=cases/case%.ini) $(SV) scripts/consistent_forms.py
	@mkdir -p $(dir $@)
	$(PY) scripts/consistent_forms.py $(SV) $(CASES:%=cases/case%.ini) > $@.tmp && mv $@.tmp $@
# and Cases 1-4's consistent improved form beside the derived one (report/correctedforms.tex)
FRAGS += $(R)/tex/consistappendix.tex
$(R)/data/consform%.tex: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) solve $< --model consistent --form improved --format tex -o $@ 2>/dev/null
$(R)/tex/consistappendix.tex: $(PCASES:%=$(R)/data/corrform%.tex) $(PCASES:%=$(R)/data/consform%.tex) scripts/consistent_forms.py scripts/forms_appendix.py
	@mkdir -p $(dir $@)
	$(PY) scripts/consistent_forms.py appendix $(R)/data > $@.tmp && mv $@.tmp $@
# claim M4 (paper/claims.tsv) reads \csclaimu
$(R)/tex/claimsverdicts.tex: $(R)/tex/consistent.tex
# ---- issue 10: check --scan, --constants authors, --with-printed-rates (report/forensics.tex)
SCAN1  := beta1=0.78:0.80:201
$(R)/data/scan%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --scan $(SCAN1) -o $@
$(R)/data/scanmass%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --scan beta1_mass=0.78:0.80:201 -o $@
$(R)/data/scanfine%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --constants authors --scan beta1=0.7920:0.7940:201 -o $@
$(R)/data/scanfinemass%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --constants authors --scan beta1_mass=0.7920:0.7940:201 -o $@
$(R)/data/b2scan%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --scan beta1=0.793:0.793:1 --scan beta2=0.5687:0.5690:301 -o $@
$(R)/data/acheck%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --constants authors -o $@
$(R)/data/rcheck%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --constants authors --with-printed-rates -o $@
$(R)/data/pcheck%.tsv: cases/case%.ini paper/case%.printed paper/errata.tsv $(SV)
	@mkdir -p $(dir $@)
	$(SV) check $< paper/case$*.printed --with-printed-rates -o $@
$(R)/data/scan%total.tsv: $(foreach k,$(PCASES),$(R)/data/scan%$(k).tsv) scripts/scan_total.py
	$(PY) scripts/scan_total.py $(filter %.tsv,$^) > $@.tmp && mv $@.tmp $@
$(R)/data/scantotal.tsv: $(PCASES:%=$(R)/data/scan%.tsv) scripts/scan_total.py
	$(PY) scripts/scan_total.py $(filter %.tsv,$^) > $@.tmp && mv $@.tmp $@
FORENSICDATA := $(foreach p,check acheck rcheck pcheck,$(PCASES:%=$(R)/data/$(p)%.tsv)) $(R)/data/b2scan1.tsv \
          $(R)/data/b2scan2.tsv $(foreach t,scan scanmass scanfine scanfinemass,$(R)/data/$(t)total.tsv)
$(R)/tex/forensics.tex: $(FORENSICDATA) scripts/forensics_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/forensics_tables.py $(R)/data > $@.tmp && mv $@.tmp $@
$(R)/fig/scan.tex: $(R)/data/scantotal.tsv $(R)/data/scanmasstotal.tsv figures/scan.gp | deps-report
	@mkdir -p $(dir $@)
	gnuplot -e "all='$<'; mass='$(R)/data/scanmasstotal.tsv'; out='$@'; \
	  lo=$$(sed -n 's/^# window \([^ ]*\) .*/\1/p' $<); hi=$$(sed -n 's/^# window [^ ]* \([^ ]*\) .*/\1/p' $<)" figures/scan.gp
	$(call NORMPDF,$(@:.tex=.pdf))

# Appendix D compact (issue 20): the corrected forms with P(s), V(s) beside the
# printed ones, the coefficients in one table (scripts/forms_appendix.py)
FRAGS  += $(R)/tex/appendixD.tex
$(R)/data/corrform%.tex: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) solve $< --model derived --form improved --format tex -o $@ 2>/dev/null
$(R)/data/corrform%.json: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) solve $< --model derived --form improved --format json -o $@ 2>/dev/null
# the slow functions as Chebyshev coefficients (solve --format cheb, issue 30.6),
# checked against analytic over the slew by scripts/cheb_eval.py ("worst bound")
$(R)/data/corrcheb%.tsv: cases/case%.ini $(SV)
	@mkdir -p $(dir $@)
	$(SV) solve $< --model derived --form improved --format cheb -o $@ 2>/dev/null
$(R)/data/corrchebcheck%.txt: $(R)/data/corrcheb%.tsv cases/case%.ini scripts/cheb_eval.py
	$(SV) analytic cases/case$*.ini --model derived --form improved --to slew --points 301 -o $@.an 2>/dev/null
	$(PY) scripts/cheb_eval.py $< $@.an > $@.tmp && mv $@.tmp $@ && rm -f $@.an
$(R)/tex/appendixD.tex: $(CASES:%=$(R)/data/corrform%.tex) $(CASES:%=$(R)/data/corrform%.json) $(PCASES:%=paper/case%.printed) scripts/forms_appendix.py \
    $(CASES:%=$(R)/data/corrcheb%.tsv) $(CASES:%=$(R)/data/corrchebcheck%.txt)
	@mkdir -p $(dir $@)
	$(PY) scripts/forms_appendix.py $(R)/data > $@.tmp && mv $@.tmp $@
# Exercise 7's hand-over numbers from the program (scripts/report_tables.py handover)
FRAGS  += $(R)/tex/handover.tex
$(R)/tex/handover.tex: $(R)/data/solve1.json scripts/report_tables.py
	@mkdir -p $(dir $@)
	$(PY) scripts/report_tables.py handover $< > $@.tmp && mv $@.tmp $@
# Appendix B two cases a row: each case's (51)/(52) re-broken for half the width
FRAGS  += $(CASES:%=$(R)/tex/formsb%.tex) $(R)/tex/exactformsb1.tex
$(R)/tex/formsb%.tex: $(R)/tex/forms%.tex scripts/forms_appendix.py
	$(PY) scripts/forms_appendix.py rebreak $< > $@.tmp && mv $@.tmp $@
$(R)/tex/exactformsb%.tex: $(R)/tex/exactforms%.tex scripts/forms_appendix.py
	$(PY) scripts/forms_appendix.py rebreak $< > $@.tmp && mv $@.tmp $@
# report.pdf (the article) and notes.pdf (the companion), each in its own
# latexmk output directory so that the two can run side by side
report.pdf notes.pdf: %.pdf: %.tex $(REPORTTEX) $(FRAGS) $(FIGS) | deps-report
	@mkdir -p $(R)/latex-$*
	$(TEXENV) latexmk -pdf -interaction=nonstopmode -halt-on-error -outdir=$(R)/latex-$* $*.tex > $(R)/latexmk-$*.log 2>&1 \
	  || { tail -40 $(R)/latexmk-$*.log; exit 1; }
	@# latexmk sometimes stops one run early with labels or longtable widths still moving: finish the job
	@for i in 1 2 3; do grep -qE 'Rerun to get|Rerun LaTeX|widths have changed' $(R)/latex-$*/$*.log || break; \
	  $(TEXENV) latexmk -g -pdf -interaction=nonstopmode -halt-on-error -outdir=$(R)/latex-$* $*.tex >> $(R)/latexmk-$*.log 2>&1 \
	  || { tail -40 $(R)/latexmk-$*.log; exit 1; }; done
	cp $(R)/latex-$*/$*.pdf $@

# ---------------------------------------------------------------- fuzzing
# make fuzz [FUZZ_SECONDS=60]: libFuzzer (Debian's clang) on the case reader and
# the printed parser, from the seed corpora; crashes land in tests/fuzz/crashes/
# (keep them: make test replays them under the sanitizers).
FUZZ_SECONDS ?= 60
FUZZFLAGS := -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
$(BUILD)/fuzz/fuzz_%: tests/fuzz/lf_%.c tests/fuzz/targets.c $(LIBSRC) | deps-fuzz
	@mkdir -p $(dir $@)
	clang -std=c11 $(FUZZFLAGS) -Isrc $(GSL_CFLAGS) $< tests/fuzz/targets.c $(LIBSRC) $(GSL_LIBS) -lm -pthread -o $@
fuzz: $(BUILD)/fuzz/fuzz_case $(BUILD)/fuzz/fuzz_printed
	@for t in case printed; do \
	  mkdir -p $(BUILD)/fuzz/corpus_$$t && cp -n tests/fuzz/$$t/* $(BUILD)/fuzz/corpus_$$t/ 2>/dev/null; \
	  echo "fuzz: $$t for $(FUZZ_SECONDS) s"; \
	  $(BUILD)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -dict=tests/fuzz/$$t.dict -max_len=4096 \
	    -artifact_prefix=tests/fuzz/crashes/$$t- $(BUILD)/fuzz/corpus_$$t 2>&1 | tail -3 || exit 1; \
	done

# make memcheck: one run of each command under valgrind, failing on any error
memcheck: $(BUILD)/slewvop
	@command -v valgrind >/dev/null || { echo "memcheck: valgrind is not installed (Debian: apt-get install valgrind)"; exit 1; }
	@set -e; V="valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite"; \
	for c in "integrate cases/case1.ini --points 51" "solve cases/case1.ini" "solve cases/case8.ini --format json" \
	         "solve cases/case2.ini --format tex" "analytic cases/case3.ini --points 51" \
	         "check cases/case1.ini paper/case1.printed" "check cases/case1.ini paper/case1.printed --format json" "compare cases/case4.ini --points 201" "trace cases/case1.ini" \
	         "sweep cases/case1.ini --vary r_v=60:70:2 -j 2" "integrate cases/nope.ini" \
	         "params cases/physical.ini --format json" "warmup --points 101 --format json" \
	         "budget cases/case1.ini --format json" "frequencies cases/case1.ini --model full" \
	         "truncation cases/case1.ini --modes 2 --points 201" "check cases/case1.ini paper/case1.printed --scan beta1=0.78:0.80:3" \
	         "check cases/case2.ini paper/case2.printed --with-printed-rates --constants authors" \
	         "solve cases/case1.ini --model derived --form paper --format json" "solve cases/case3.ini --form improved" \
	         "compare cases/case1.ini --model full --handover exact --points 201" "trace cases/case1.ini --explain --exercise 3" \
	         "sweep cases/case1.ini --random 2 --seed 3 -j 2" "integrate cases/case1.ini --model full --modes 3 --points 51"; do \
	  rc=0; $$V $(SV) $$c > /dev/null 2>$(BUILD)/memcheck.err || rc=$$?; \
	  if [ $$rc = 99 ]; then cat $(BUILD)/memcheck.err; echo "memcheck: FAIL $$c"; exit 1; fi; \
	  echo "memcheck: clean: slewvop $$c (exit $$rc)"; \
	done

clean:
	rm -rf $(BUILD) report.pdf notes.pdf

# ---------------------------------------------------------------- issue 18
# corrected_section.py reads the corrected forms (solve JSON, LaTeX) and the improved form's
# compare of the rules above rather than running the same commands again
$(R)/tex/corrected.tex: $(SV) scripts/corrected_section.py $(CASES:%=cases/case%.ini) $(PCASES:%=paper/case%.printed) \
    $(CASES:%=$(R)/data/corrform%.json) $(CASES:%=$(R)/data/corrform%.tex) $(CASES:%=$(CL)/cmp_improved_twelfth%.json)
	@mkdir -p $(R)/tex $(R)/data
	$(PY) scripts/corrected_section.py $(SV) $(R) > $(R)/data/corrected_section.txt
$(R)/tex/correctedforms.tex $(R)/data/corrected_fig.tsv $(R)/data/corrected_fig.dt: $(R)/tex/corrected.tex
	@test -f $@
$(R)/tex/correctedrandom.tex: $(SV) scripts/corrected_random.py scripts/claims_random.py
	@mkdir -p $(dir $@) $(R)/data/corrected_random
	$(PY) scripts/corrected_random.py $(SV) $(CORR_N) 1 --realistic $(R)/data/corrected_random --to orbit --tex $@.tmp > $(R)/data/corrected_random_orbit.txt && mv $@.tmp $@
$(R)/tex/correctedrandomT.tex: $(SV) scripts/corrected_random.py scripts/claims_random.py
	@mkdir -p $(dir $@) $(R)/data/corrected_randomT
	$(PY) scripts/corrected_random.py $(SV) $(CORR_N) 1 --realistic $(R)/data/corrected_randomT --to twelfth --tex $@.tmp > $(R)/data/corrected_random_twelfth.txt && mv $@.tmp $@
$(R)/fig/corrected.tex: $(R)/data/corrected_fig.tsv $(R)/data/corrected_fig.dt figures/corrected.gp | deps-report
	$(call gpfig,figures/corrected.gp,; dt=$$(cat $(R)/data/corrected_fig.dt))
