# bvhlab: `make test` and `make report` are the whole setup; `make help` lists the rest.
SHELL := /bin/bash
PYTHON := /usr/bin/python3
RELEASE := build/release
SANITIZE := build/sanitize
RENDER := $(RELEASE)/bin/bvhlab-render
BIN := $(RELEASE)/bin

# PROFILE=full (default) or quick. Quick results and reports live apart, so a quick run never
# replaces the full measurements the committed report was made from.
PROFILE ?= full
HOST := $(shell hostname -s)
ifeq ($(PROFILE),quick)
RESULTS := results/$(HOST)/quick
else ifeq ($(PROFILE),full)
RESULTS := results/$(HOST)
else
$(error PROFILE must be full or quick, not '$(PROFILE)')
endif
EXPERIMENTS := $(sort $(basename $(notdir $(wildcard experiments/*.json))))
RESULT_FILES := $(EXPERIMENTS:%=$(RESULTS)/%.json)

.PHONY: help deps build build-sanitize test test-cpp test-sanitize test-python report images tune-cutoff clean bench FORCE

help: ## list the targets
	@awk -F ':.*## ' '/^[a-z%-]+:.*## / {printf "  %-16s %s\n", $$1, $$2}' $(MAKEFILE_LIST)

deps: ## install missing Debian packages (as root), or print the command
	@scripts/deps.sh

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
	BVHLAB_QUICK_RESULTS=results/$(HOST)/quick BVHLAB_BIN=$(BIN) $(PYTHON) -m pytest -q experiments cpp/tools analysis

test: test-cpp test-sanitize test-python ## every test: C++ (release and sanitizers) and Python

bench: $(RESULT_FILES) ## run every experiment not yet run since its binary or file changed

bench-%: build ## run one experiment now (make bench-homework_table)
	@$(PYTHON) experiments/run.py experiments/$*.json --profile $(PROFILE) --bin $(BIN) --results $(RESULTS)

# A results file is remade when its experiment file or its binary changed. The binary's rule
# always asks the build, which relinks it only when its sources changed.
$(RESULTS)/%.json: experiments/%.json $(BIN)/bench_%
	@$(PYTHON) experiments/run.py $< --profile $(PROFILE) --bin $(BIN) --results $(RESULTS)

# Whole-process times: the render tool under /usr/bin/time, not a benchmark binary.
$(RESULTS)/process_times.json: experiments/process_times.json experiments/process_times.py $(RENDER)
	@$(PYTHON) experiments/run.py $< --profile $(PROFILE) --bin $(BIN) --results $(RESULTS)

$(BIN)/bench_%: FORCE | build
	@:

# Made through a pattern rule, the binaries would count as intermediate and be deleted after a
# run that built them (a fresh clone's), so the next run would relink them and measure again.
.PRECIOUS: $(BIN)/bench_%

$(RENDER): FORCE | build
	@:

FORCE:

# Images written by bvhlab's own tool: renders at a few N, the homework's "images of the
# hierarchy", and heatmaps of box tests per pixel for the homework tree and its variants.
IMAGES := reports/images
IMAGE_STAMP := $(IMAGES)/.made
images: $(IMAGE_STAMP) ## renders, hierarchy images and heatmaps (reports/images/)

$(IMAGE_STAMP): $(RENDER) Makefile
	@mkdir -p $(IMAGES)
	@echo "images: rendering into $(IMAGES)/"
	@set -e; for n in 100 10000 1000000; do \
	  $(RENDER) --spheres $$n --out $(IMAGES)/render-$$n.png > /dev/null; done
	@set -e; for n in 1000 100000; do \
	  $(RENDER) --spheres $$n --hierarchy $(IMAGES)/hierarchy-$$n.png --levels 1,3,6 --no-counts > /dev/null; done
	@set -e; for b in homework longest_axis; do \
	  $(RENDER) --spheres 100000 --builder $$b --heatmap $(IMAGES)/heatmap-$$b-100000.png > /dev/null; done
	@touch $@

REPORT_OUT := $(if $(filter quick,$(PROFILE)),reports/quick,reports)
report: $(REPORT_OUT)/report.md ## measure what changed, then regenerate the report (PROFILE=quick: reports/quick/)

$(REPORT_OUT)/report.md: $(RESULT_FILES) $(IMAGE_STAMP) $(wildcard analysis/*.py) $(wildcard results/*/*.json)
	$(PYTHON) -m analysis.report --results results --host $(HOST) --profile $(PROFILE) --out $(REPORT_OUT)

tune-cutoff: $(RESULTS)/insertion_cutoff.json ## pick this machine's insertion-sort breakpoint
	$(PYTHON) -m analysis.tune_cutoff $< --out $(RESULTS)/tuned.json

clean: ## remove build outputs
	rm -rf build
