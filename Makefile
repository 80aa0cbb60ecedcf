# bvhlab: `make test` and `make report` are the whole setup; `make help` lists the rest.
SHELL := /bin/bash
PYTHON := /usr/bin/python3
# $(call quote,TEXT): TEXT as one shell word, whatever it holds. Every value a user can set (a
# variable, a goal) reaches the shell only so, never to be read as shell syntax.
quote = '$(subst ','\'',$(1))'
quote_each = $(foreach word,$(1),$(call quote,$(word)))
RELEASE := build/release
SANITIZE := build/sanitize
RENDER := $(RELEASE)/bin/bvhlab-render
BIN := $(RELEASE)/bin

# Never two things at once, even under make -j: two timed runs would slow each other.
.NOTPARALLEL:

# PROFILE=full (default) or quick. Quick results and reports live apart, so a quick run never
# replaces the full measurements the committed report was made from.
PROFILE ?= full
# Timings belong to the machine they were measured on, so results are kept per machine name.
MACHINE ?= $(shell hostname -s)
ifneq ($(words $(MACHINE))$(findstring /,$(MACHINE)),1)
$(error MACHINE must be one word without '/', not '$(MACHINE)')
endif
ifeq ($(PROFILE),quick)
RESULTS := results/$(MACHINE)/quick
else ifeq ($(PROFILE),full)
RESULTS := results/$(MACHINE)
else
$(error PROFILE must be full or quick, not '$(PROFILE)')
endif
EXPERIMENT_FILES := $(sort $(wildcard experiments/*.json))
EXPERIMENTS := $(patsubst experiments/%.json,%,$(EXPERIMENT_FILES))
# The runner names the run that holds the measuring lock by this, to a run that waits for it. It
# reaches the runner through the environment only, never a command line.
export BVHLAB_CALLER := $(strip make $(MAKECMDGOALS) PROFILE=$(PROFILE) MACHINE=$(MACHINE))
# The tool's default cutoff is this machine's tuned one (make tune-cutoff), by MACHINE, not host.
export BVHLAB_TUNED ?= $(CURDIR)/results/$(MACHINE)/tuned.json
PY := $(call quote,$(PYTHON))
RUN := $(PY) experiments/run.py --profile $(call quote,$(PROFILE)) --bin $(call quote,$(BIN)) \
	--results $(call quote,$(RESULTS))

.PHONY: help deps deps-analysis build build-sanitize test test-cpp test-sanitize test-python report analysis images tune-cutoff replicate clean bench FORCE

help: ## list the targets
	@awk -F ':.*## ' '/^[a-z%-]+:.*## / {printf "  %-16s %s\n", $$1, $$2}' $(call quote_each,$(MAKEFILE_LIST))
	@echo "  variables: PROFILE=full|quick (now "$(call quote,$(PROFILE))"), MACHINE=name of the results' machine (now "$(call quote,$(MACHINE))")"

deps: ## install missing Debian packages (as root), or print the command
	@scripts/deps.sh

deps-analysis: ## only the Debian packages the analysis needs
	@scripts/deps.sh analysis

build: deps ## configure and build the release preset
	@cmake --preset release >/dev/null
	@cmake --build --preset release

build-sanitize: deps ## configure and build the ASan+UBSan preset
	@cmake --preset sanitize >/dev/null
	@cmake --build --preset sanitize

test-cpp: build ## GoogleTest suite, release preset
	ctest --preset release

test-sanitize: build-sanitize ## GoogleTest suite under ASan and UBSan
	ctest --preset sanitize

test-python: build ## pytest: experiment files, quick-profile results, analysis, injected faults
	@$(MAKE) --no-print-directory bench PROFILE=quick
	BVHLAB_QUICK_RESULTS=$(call quote,results/$(MACHINE)/quick) BVHLAB_BIN=$(call quote,$(BIN)) $(PY) -m pytest -q experiments cpp/tools analysis faults

test: test-cpp test-sanitize test-python ## every test: C++ (release and sanitizers) and Python

# One runner for every stale experiment, so it counts them: experiment k of n, with an ETA.
# It decides what is stale (results older than the experiment file or binary) once it holds
# the measuring lock, so a fresh clone's second make bench measures nothing.
bench: build ## run every experiment not yet run since its binary or file changed -> results/MACHINE/
	@$(RUN) --only-stale $(call quote_each,$(EXPERIMENT_FILES))

# One experiment now: a rule for each experiments/NAME.json, made from the list, so that no other
# name reaches a recipe. Any other bench-... is the rule below, refused by make before anything
# runs (the pattern would otherwise take any text as its stem: a path, '%', a shell command).
BENCH_ONE := $(addprefix bench-,$(EXPERIMENTS))
.PHONY: $(BENCH_ONE)
$(BENCH_ONE): bench-%: build
	@$(RUN) $(call quote,experiments/$*.json)

bench-%: ## run one experiment now (make bench-homework_table)
	$(error no experiment named '$*': bench-NAME takes the NAME of experiments/NAME.json, one of: $(EXPERIMENTS))

# The tool's rule always asks the build, which relinks it only when its sources changed, so the
# images are rendered again only then.
$(RENDER): FORCE | build
	@:

FORCE:

# Images written by bvhlab's own tool: renders at a few N, the homework's "images of the
# hierarchy", and heatmaps of box tests per pixel for the homework tree and its variants.
IMAGES := reports/images
IMAGE_STAMP := $(IMAGES)/.made
images: $(IMAGE_STAMP) ## renders, hierarchy images and heatmaps (reports/images/)

$(IMAGE_STAMP): $(RENDER) Makefile scripts/render_images.sh
	@$(PY) experiments/measure_lock.py scripts/render_images.sh $(call quote,$(RENDER)) $(call quote,$(IMAGES))
	@touch $(call quote,$@)

REPORT_OUT := $(if $(filter quick,$(PROFILE)),reports/quick,reports)
ANALYSIS := $(PY) -m analysis.report --results results --machine $(call quote,$(MACHINE)) \
	--profile $(call quote,$(PROFILE)) --out $(call quote,$(REPORT_OUT)) --images $(call quote,$(IMAGES))
report: bench images ## measure what is stale, render the images, regenerate the report (PROFILE=quick: reports/quick/)
	$(ANALYSIS)

analysis: deps-analysis ## regenerate the report from the results present: measures, builds and renders nothing
	$(ANALYSIS)

# A second, later measurement of every experiment, kept apart from the first, which stays as it
# is: the report sets each claim's verdict in the replicate beside the first run's.
REPLICATE := $(RESULTS)/replicate
replicate: build ## measure every experiment again into results/MACHINE/replicate/ (the first run kept)
	@$(PY) experiments/run.py --profile $(call quote,$(PROFILE)) --bin $(call quote,$(BIN)) \
		--results $(call quote,$(REPLICATE)) $(call quote_each,$(EXPERIMENT_FILES))

# The breakpoint is picked on one run (the sweep, measured if stale) and tested on another,
# always measured anew in fresh processes, so that the pick's own luck does not adopt it: the
# winner is written only if it beats the homework's 8 by the margin there. Only the full
# profile's decision is kept, since the tools read results/MACHINE/tuned.json whatever PROFILE.
CONFIRM := $(RESULTS)/confirm
TUNED_OUT := $(if $(filter full,$(PROFILE)),--out $(call quote,results/$(MACHINE)/tuned.json))
tune-cutoff: build ## breakpoint picked on a sweep, tested on a fresh run -> results/MACHINE/tuned.json (PROFILE=quick: prints the decision, writes no tuned file)
	@$(RUN) --only-stale experiments/insertion_cutoff.json
	@$(PY) experiments/run.py --profile $(call quote,$(PROFILE)) --bin $(call quote,$(BIN)) \
		--results $(call quote,$(CONFIRM)) experiments/insertion_cutoff.json
	$(PY) -m analysis.tune_cutoff $(call quote,$(RESULTS)/insertion_cutoff.json) \
		--confirm $(call quote,$(CONFIRM)/insertion_cutoff.json) $(TUNED_OUT)

clean: ## remove build outputs
	rm -rf build
