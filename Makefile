# bvhlab: `make test` and `make report` are the whole setup; `make help` lists the rest.
SHELL := /bin/bash
PYTHON := /usr/bin/python3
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
# The runner names the run that holds the measuring lock by this, to a run that waits for it.
export BVHLAB_CALLER := make $(MAKECMDGOALS) PROFILE=$(PROFILE) MACHINE=$(MACHINE)
# The tool's default cutoff is this machine's tuned one (make tune-cutoff), by MACHINE, not host.
export BVHLAB_TUNED ?= $(CURDIR)/results/$(MACHINE)/tuned.json
RUN := $(PYTHON) experiments/run.py --profile $(PROFILE) --bin $(BIN) --results $(RESULTS)

.PHONY: help deps deps-analysis build build-sanitize test test-cpp test-sanitize test-python report analysis images tune-cutoff clean bench FORCE

help: ## list the targets
	@awk -F ':.*## ' '/^[a-z%-]+:.*## / {printf "  %-16s %s\n", $$1, $$2}' $(MAKEFILE_LIST)
	@echo "  variables: PROFILE=full|quick (now $(PROFILE)), MACHINE=name of the results' machine (now $(MACHINE))"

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

test-python: build ## pytest: experiment files, quick-profile results, analysis
	@$(MAKE) --no-print-directory bench PROFILE=quick
	BVHLAB_QUICK_RESULTS=results/$(MACHINE)/quick BVHLAB_BIN=$(BIN) $(PYTHON) -m pytest -q experiments cpp/tools analysis

test: test-cpp test-sanitize test-python ## every test: C++ (release and sanitizers) and Python

# One runner for every stale experiment, so it counts them: experiment k of n, with an ETA.
# It decides what is stale (results older than the experiment file or binary) once it holds
# the measuring lock, so a fresh clone's second make bench measures nothing.
bench: build ## run every experiment not yet run since its binary or file changed -> results/MACHINE/
	@$(RUN) --only-stale $(EXPERIMENT_FILES)

bench-%: build ## run one experiment now (make bench-homework_table)
	@$(RUN) experiments/$*.json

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
	@$(PYTHON) experiments/measure_lock.py scripts/render_images.sh $(RENDER) $(IMAGES)
	@touch $@

REPORT_OUT := $(if $(filter quick,$(PROFILE)),reports/quick,reports)
ANALYSIS := $(PYTHON) -m analysis.report --results results --machine $(MACHINE) --profile $(PROFILE) --out $(REPORT_OUT) --images $(IMAGES)
report: bench images ## measure what is stale, render the images, regenerate the report (PROFILE=quick: reports/quick/)
	$(ANALYSIS)

analysis: deps-analysis ## regenerate the report from the results present: measures, builds and renders nothing
	$(ANALYSIS)

tune-cutoff: build ## pick this machine's insertion-sort breakpoint -> results/MACHINE/tuned.json
	@$(RUN) --only-stale experiments/insertion_cutoff.json
	$(PYTHON) -m analysis.tune_cutoff $(RESULTS)/insertion_cutoff.json --out $(RESULTS)/tuned.json

clean: ## remove build outputs
	rm -rf build
