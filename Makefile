# One entry point. `make demo` and `make test` each set up .venv on a fresh machine first.
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
export MUJOCO_GL ?= egl

.PHONY: demo test lint bench bench-game docs docs-serve clean

$(STAMP): pyproject.toml tests/example_sport/pyproject.toml
	python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test]'
	$(PY) -m pip install -q --no-deps -e tests/example_sport  # a third-party sport, for tests/plugins
	touch $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/ballthrow demo

# the suite runs on every core (pytest-xdist; compiled kernels are cached on disk, shared by the
# workers); PYTEST_WORKERS=0 runs it in one process
PYTEST_WORKERS ?= auto
test: $(STAMP)
	$(VENV)/bin/ruff check ballthrow tests benchmarks
	$(VENV)/bin/lint-imports
	$(PY) -m pytest -q -n $(PYTEST_WORKERS)

bench: $(STAMP)
	$(PY) benchmarks/run_all.py

bench-game: $(STAMP)
	$(PY) benchmarks/game.py

# the docs site (mkdocs.yml) into site/; `make test` builds it too, strictly, inside pytest (tests/docs)
docs: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs build --strict --site-dir site

docs-serve: $(STAMP)
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs serve --dev-addr 127.0.0.1:8001

clean:
	rm -rf $(VENV) site renders/*.mp4 .pytest_cache
