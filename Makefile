# Two commands for a newcomer:  `make run` (the default workflow) and `make test`.
# Both bootstrap first: a .venv with the pinned LAMMPS/MPICH wheels and Snakemake 9,
# Debian's YADE (installed with apt-get when missing, as root), and a stack check.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
CORES  ?= 2
APT_PACKAGES := yade clang-format

.PHONY: all bootstrap system-packages verify run test lint bench report clean

all: run

bootstrap: $(STAMP) system-packages verify

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test]"
	touch $(STAMP)

# YADE and clang-format come from Debian; install them only when missing.
system-packages:
	@missing=""; \
	command -v yade >/dev/null 2>&1 || missing="$$missing yade"; \
	command -v clang-format >/dev/null 2>&1 || missing="$$missing clang-format"; \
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

verify: $(STAMP)
	$(BIN)/python -m stf.verify_stack

run: bootstrap
	$(BIN)/snakemake --cores $(CORES)

test: bootstrap
	$(BIN)/python -m pytest -n $(CORES) --durations=15 tests

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

bench: bootstrap
	mkdir -p benchmarks
	for b in tests/benchmarks/bench_*.py; do $(BIN)/python $$b | tee benchmarks/$$(basename $$b .py).txt; done

report: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --report results/report.html

clean:
	rm -rf results logs benchmarks .snakemake
