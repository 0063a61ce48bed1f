# Set-up and entry points. Both targets create .venv when it is missing and install the package into it.
PYTHON ?= python3
VENV   ?= .venv
PY      = $(VENV)/bin/python
JOBS   ?= 2

.PHONY: reproduce test install bench clean-results

$(VENV)/.installed: pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test]"
	touch $@

install: $(VENV)/.installed

reproduce: install
	$(VENV)/bin/snakemake -j$(JOBS) --configfile config/config.yaml

test: install
	NUMBA_CACHE_DIR=$${NUMBA_CACHE_DIR:-$(CURDIR)/.numba_cache} $(PY) -m pytest -q -ra -n 2 --dist loadfile tests

bench: install
	$(PY) -m dem bench --json

clean-results:
	rm -rf results/* .snakemake
