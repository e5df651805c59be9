# Two commands for a newcomer:  `make run` (the default workflow) and `make test`.
# Both bootstrap first: a .venv with the locked Python environment (requirements.lock: the
# pinned LAMMPS/MPICH wheels, Snakemake 9 and its SLURM executor, the test, lint and docs tools),
# Debian's YADE (installed with apt-get when missing, as root), and a stack check.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
CORES  ?= 2
APT_PACKAGES := yade clang-format
LINT_PACKAGES := clang-format

.PHONY: all bootstrap system-packages lint-packages verify run test test-slurm lint format lock docs bench report study onset dst debye convergence oscillatory-grid oscillatory-stiffness gap-series dst-058 clean

all: run

bootstrap: $(STAMP) system-packages verify

$(STAMP): pyproject.toml requirements.lock
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.lock
	$(BIN)/python -m pip install --quiet --no-deps -e .
	touch $(STAMP)

# Re-resolve the locked environment from pyproject.toml in a scratch venv.
lock:
	rm -rf .lock-venv
	$(PYTHON) -m venv .lock-venv
	.lock-venv/bin/python -m pip install --quiet --upgrade pip
	.lock-venv/bin/python -m pip install --quiet -e ".[test,lint,slurm,docs]"
	{ echo "# Locked Python environment of the project (make bootstrap installs exactly this, then the"; \
	  echo "# project itself with --no-deps). Regenerate with \`make lock\` after changing pyproject.toml."; \
	  .lock-venv/bin/python -m pip freeze --exclude-editable | sort -f; } > requirements.lock
	rm -rf .lock-venv

# YADE and clang-format come from Debian. $(call debian_packages,LIST) installs the packages of
# LIST whose command (named as the package) is missing; as root, else it prints the command.
define debian_packages
	@missing=""; \
	for package in $(1); do \
	  command -v $$package >/dev/null 2>&1 || missing="$$missing $$package"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = "0" ]; then \
	    echo "installing Debian packages:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	  else \
	    echo "missing Debian packages:$$missing; run as root:"; \
	    echo "  sudo apt-get update && sudo DEBIAN_FRONTEND=noninteractive apt-get install -y$$missing"; \
	    exit 1; \
	  fi; \
	fi
endef

system-packages:
	$(call debian_packages,$(APT_PACKAGES))

# make lint needs clang-format only (not YADE)
lint-packages:
	$(call debian_packages,$(LINT_PACKAGES))

verify: $(STAMP)
	$(BIN)/python -m stf.verify_stack

run: bootstrap
	$(BIN)/snakemake --cores $(CORES)

test: bootstrap
	$(BIN)/python -m pytest -n $(CORES) --durations=15 tests

# The same checks as .pre-commit-config.yaml (pre-commit runs them on changed files).
lint: $(STAMP) lint-packages
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/snakefmt --check Snakefile workflow/rules
	clang-format --dry-run -Werror plugins/*/*.cpp plugins/*/*.h

format: $(STAMP)
	$(BIN)/ruff check --fix .
	$(BIN)/ruff format .
	$(BIN)/snakefmt Snakefile workflow/rules
	clang-format -i plugins/*/*.cpp plugins/*/*.h

# The test on a real one-node SLURM (root; installs slurm-wlm and munge when missing; CI runs it
# after `make test`). -rP prints its timings line.
test-slurm: bootstrap
	{ command -v slurmctld && command -v munged; } >/dev/null 2>&1 || { apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge; }
	STF_SLURM_TEST=1 $(BIN)/python -m pytest -m slurm -rP tests/test_figures_slurm.py

bench: bootstrap
	mkdir -p benchmarks
	for b in tests/benchmarks/bench_*.py; do $(BIN)/python $$b | tee benchmarks/$$(basename $$b .py).txt; done
	$(BIN)/python tests/benchmarks/profile_periodic.py --perf | tee benchmarks/profile_periodic.txt

# The study (profiles/study/study.yaml, <= 2 h on 2 cores, resumable: rerun the same command),
# then its tables and provenance (command, commit, wall and CPU time) into docs/results/study/.
study: bootstrap
	$(BIN)/python -m stf.publish --out docs/results/study -- \
	  $(BIN)/snakemake --cores $(CORES) --configfile profiles/study/study.yaml
	$(BIN)/python -m stf.study_summary docs/results/study --readme docs/results/study/README.md
	$(BIN)/python -m stf.study_summary docs/results/study --readme README.md

# The onset sweep (profiles/onset/onset.yaml: the stress-controlled flow curve through the
# thickening onset at three solid fractions, ~2.5 h on 2 cores, resumable), then its tables,
# figure and provenance into docs/results/onset/.
onset: bootstrap
	$(BIN)/python -m stf.publish --out docs/results/onset --tables periodic -- \
	  $(BIN)/snakemake results/micro/periodic/flow_curve_stress.csv results/figures/onset.png \
	  --cores $(CORES) --keep-going --configfile profiles/onset/onset.yaml

# The controller on a known S-curve (profiles/dst/dst.yaml: friction coefficient 1 at phi 0.57,
# rate and stress control side by side, ~1.1 h on 2 cores, resumable) into docs/results/dst/.
dst: bootstrap
	$(BIN)/python -m stf.publish --out docs/results/dst --tables periodic -- \
	  $(BIN)/snakemake results/micro/periodic/flow_curve_stress.csv results/figures/onset.png \
	  results/micro/periodic/controller_stability.csv \
	  --cores $(CORES) --keep-going --configfile profiles/dst/dst.yaml

# The same case at phi 0.58 (profiles/dst/phi058.yaml over profiles/dst/dst.yaml, ~1.2 h on 2
# cores, resumable) into docs/results/dst_058/.
dst-058: bootstrap
	$(BIN)/python -m stf.publish --out docs/results/dst_058 --tables periodic -- \
	  $(BIN)/snakemake results/micro/periodic/flow_curve_stress.csv results/figures/onset.png \
	  results/micro/periodic/controller_stability.csv \
	  --cores $(CORES) --keep-going --configfile profiles/dst/dst.yaml profiles/dst/phi058.yaml

# How the onset scales with the Debye length (profiles/debye/debye.yaml: lambda_D 2.5, 5 and 10 nm
# at phi 0.57, ~40 min on 2 cores, resumable) into docs/results/debye/.
debye: bootstrap
	$(BIN)/python -m stf.publish --out docs/results/debye --tables periodic -- \
	  $(BIN)/snakemake results/micro/periodic/onset_stress.csv \
	  --cores $(CORES) --keep-going --configfile profiles/debye/debye.yaml

# The oscillatory grid (profiles/oscillatory_grid/oscillatory_grid.yaml: frictional and
# frictionless, 100 Hz-10 kHz x gamma0 1e-4-1 on 100 spheres, ~1.7 h on 2 cores, resumable), its
# Cox-Merz table, figures and the design map under both film laws into docs/results/oscillatory/.
oscillatory-grid: bootstrap
	$(BIN)/python -m stf.publish --out docs/results/oscillatory --tables oscillatory -- \
	  $(BIN)/snakemake results/micro/periodic/oscillatory_cox_merz.csv \
	  results/figures/oscillatory_moduli.png results/figures/lissajous.png \
	  results/rmm/design_map.csv --cores $(CORES) --keep-going \
	  --configfile profiles/oscillatory_grid/oscillatory_grid.yaml

# The oscillatory cell's G' against the contact stiffness (profiles/oscillatory_stiffness/: the
# production contacts x1, x2, x4 at 1 kHz and gamma0 0.158 and 1, ~40 min on 2 cores, resumable)
# into docs/results/oscillatory_stiffness/.
oscillatory-stiffness: bootstrap
	$(BIN)/python -m stf.publish --out docs/results/oscillatory_stiffness \
	  --tables oscillatory_stiffness -- \
	  $(BIN)/snakemake results/micro/periodic/oscillatory.csv --cores $(CORES) --keep-going \
	  --configfile profiles/oscillatory_stiffness/oscillatory_stiffness.yaml

# The Couette gap series (profiles/gap_series/gap_series.yaml: gaps 5-40 diameters at 10 and
# 1000 1/s, two packings; docs/couette-cell.md; resumable), its wall correction and the periodic
# bulk it is checked against, into docs/results/gap_series/.
gap-series: bootstrap
	$(BIN)/python -m stf.publish --out docs/results/gap_series --tables gap_series -- \
	  $(BIN)/snakemake results/micro/couette/wall_correction.csv \
	  results/figures/couette_profiles.png --cores $(CORES) --keep-going \
	  --configfile profiles/gap_series/gap_series.yaml

# The convergence matrix (profiles/convergence/convergence.yaml: Stokes number, stiffness, size
# and strain one at a time at phi 0.57 and 0.58; 100 runs, 10-21 CPU-h, i.e. 5-10 h on 2 cores,
# docs/convergence.md; resumable), then convergence.csv, extrapolated.csv, the figure and the
# provenance into docs/results/convergence/.
convergence: bootstrap
	$(BIN)/python -m stf.publish --out docs/results/convergence --tables convergence -- \
	  $(BIN)/snakemake results/micro/periodic/extrapolated.csv results/figures/convergence.png \
	  --cores $(CORES) --keep-going --configfile profiles/convergence/convergence.yaml

# The manual (docs/, mkdocs.yml) as a site in site/: its generated numbers must be current, and
# mkdocs treats every warning (a broken link or anchor, a page missing from the nav) as an error
# (NO_MKDOCS_2_WARNING mutes the theme's banner about MkDocs 2, which is not a build warning).
docs: $(STAMP)
	$(BIN)/python -m stf.docs_numbers --check docs
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --quiet

report: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --report results/report.html

clean:
	rm -rf results logs benchmarks .snakemake site
