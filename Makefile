# slewvop -- build, test, report.  `make`, `make test`, `make report`.
# Every target first runs scripts/deps, which installs what is missing.

CC      ?= gcc
BUILD   := build
WARN    := -std=c11 -Wall -Wextra -Werror
OPT     := -O2 -g
SAN     := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
GSL_CFLAGS = $(shell pkg-config --cflags gsl)
GSL_LIBS   = $(shell pkg-config --libs gsl)

LIBSRC  := $(filter-out src/main.c,$(wildcard src/*.c))
TESTSRC := $(wildcard tests/test_*.c)
LIBOBJ      := $(LIBSRC:src/%.c=$(BUILD)/obj/%.o)
LIBOBJ_SAN  := $(LIBSRC:src/%.c=$(BUILD)/asan/obj/%.o)
TESTS       := $(TESTSRC:tests/%.c=$(BUILD)/tests/%)
TESTS_SAN   := $(TESTSRC:tests/%.c=$(BUILD)/asan/tests/%)

.PHONY: all deps deps-report test test-plain test-asan bench report clean
.DELETE_ON_ERROR:

all: $(BUILD)/slewvop

deps:
	@scripts/deps build
deps-report:
	@scripts/deps report

$(BUILD)/obj/%.o: src/%.c $(wildcard src/*.h) | deps
	@mkdir -p $(dir $@)
	$(CC) $(WARN) $(OPT) $(GSL_CFLAGS) -c $< -o $@
$(BUILD)/asan/obj/%.o: src/%.c $(wildcard src/*.h) | deps
	@mkdir -p $(dir $@)
	$(CC) $(WARN) -O1 -g $(SAN) $(GSL_CFLAGS) -c $< -o $@

$(BUILD)/slewvop: $(BUILD)/obj/main.o $(LIBOBJ)
	$(CC) $(OPT) $^ $(GSL_LIBS) -lm -o $@
$(BUILD)/asan/slewvop: $(BUILD)/asan/obj/main.o $(LIBOBJ_SAN)
	$(CC) $(SAN) $^ $(GSL_LIBS) -lm -o $@

$(BUILD)/tests/%: tests/%.c tests/check.h $(LIBOBJ)
	@mkdir -p $(dir $@)
	$(CC) $(WARN) $(OPT) -Isrc $(GSL_CFLAGS) $< $(LIBOBJ) $(GSL_LIBS) -lm -o $@
$(BUILD)/asan/tests/%: tests/%.c tests/check.h $(LIBOBJ_SAN)
	@mkdir -p $(dir $@)
	$(CC) $(WARN) -O1 -g $(SAN) -Isrc $(GSL_CFLAGS) $< $(LIBOBJ_SAN) $(GSL_LIBS) -lm -o $@

$(BUILD)/bench: tests/bench.c $(LIBOBJ)
	$(CC) $(WARN) $(OPT) -Isrc $(GSL_CFLAGS) $< $(LIBOBJ) $(GSL_LIBS) -lm -o $@

# make test: the whole suite, then again under ASan/UBSan; ends "N passed, N failed".
test: deps-report $(BUILD)/slewvop $(TESTS) $(BUILD)/asan/slewvop $(TESTS_SAN)
	@tests/run.sh $(BUILD) $(BUILD)/asan

bench: $(BUILD)/bench
	@$(BUILD)/bench

clean:
	rm -rf $(BUILD) report.pdf
