# Set-up and entry points. Both targets create .venv when it is missing and install the package into it.
PYTHON ?= python3
VENV   ?= .venv
PY      = $(VENV)/bin/python
JOBS   ?= 2

.PHONY: reproduce report readme test install bench clean-results

$(VENV)/.installed: pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test]"
	touch $@

install: $(VENV)/.installed

# the AC calibration (4.4.2.1) first: the interface campaign waits for it, the rest fills the other cores
reproduce: install
	$(VENV)/bin/snakemake -j$(JOBS) --configfile config/config.yaml --prioritize results/wst_cohesive/ac_contact.json

# Snakemake's report of the finished run (docs/workflow.md); runs no job. Reduced run: REPORT_CONFIG=config/ci.yaml
REPORT_CONFIG ?= config/config.yaml
report: install
	$(VENV)/bin/snakemake all report_timing --report results/report.html --configfile $(REPORT_CONFIG)

# README.md's scorecard summary from the finished run's results/scorecard.csv
readme: install
	$(PY) -m dem scorecard-readme --csv results/scorecard.csv --readme README.md

test: install
	NUMBA_CACHE_DIR=$${NUMBA_CACHE_DIR:-$(CURDIR)/.numba_cache} $(PY) -m pytest -q -ra -n 2 --dist loadfile --no-loadscope-reorder tests

bench: install
	$(PY) -m dem bench --json

clean-results:
	rm -rf results/* .snakemake
