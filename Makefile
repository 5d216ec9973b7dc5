# The stable interface: make serve | site | verify | test | check.
# Every target first installs what it needs from the locks (requirements.lock,
# package-lock.json) when the local copy is missing or older than the lock.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
PY_OK  := $(VENV)/.installed
JS_OK  := node_modules/.installed
FRESH  ?=

export NO_MKDOCS_2_WARNING := 1

.PHONY: setup serve site verify test check check-content check-engine check-pages lint clean pdf screenshots

setup: $(PY_OK) $(JS_OK)

$(PY_OK): requirements.lock pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements.lock
	# the lock pins the build backend too (setuptools, wheel), so no isolated build env is fetched
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $@

$(JS_OK): package.json package-lock.json
	npm ci --no-audit --no-fund --loglevel=error
	touch $@

## verify: check every claim, print the summary, write build/report.json
verify: $(PY_OK)
	$(BIN)/python -m litproof verify $(if $(FRESH),--fresh)

## site: build site/ under --strict
site: setup
	$(BIN)/mkdocs build --strict

## pdf: build the site, then print every chapter to build/notes.pdf (Debian's Chromium through Playwright)
pdf: site
	$(BIN)/python -m litproof pdf --site site --out build/notes.pdf

## screenshots: build the site, run the browser pass over every page, and leave full-page screenshots
## (light, dark, a phone) of each in build/screenshots/ (make test shoots the home page alone)
screenshots: setup
	$(BIN)/python -m pytest -q tests/test_browser_pages.py --screenshots

## serve: verify, build and serve the site at http://127.0.0.1:8000
serve: setup verify
	$(BIN)/mkdocs serve --strict --dev-addr 127.0.0.1:8000

## test: the whole suite: engine, every claim, the site build, a real browser (one worker per core)
test: setup
	$(BIN)/python -m pytest -n auto --dist loadfile --no-loadscope-reorder

## check: lint and the fast tier (no mutation tests, no site build, no browser), in three processes at once
check: setup
	@$(MAKE) --no-print-directory -j3 $(if $(filter output-sync,$(.FEATURES)),--output-sync=target) \
		lint check-content check-engine check-pages

# The fast tier runs as two pytest processes at once, one per core, each collecting only its half:
# pytest-xdist would have every worker collect the whole suite and report through a third process,
# which on two cores costs more than it saves. CHECK_CONTENT is the first half: the content's claims,
# the doctests, the tests that import the whole content, and the math renderer's, index, checker and
# render tests, which even out the halves' times; check-engine runs every other test module, new ones
# included. Move a module from one half to the other when one half takes much longer.
FAST          := -q -m "not slow and not site and not browser"
# A warm tree includes compiled bytecode: with PYTHONDONTWRITEBYTECODE set (some shells and
# containers set it), every run compiled the engine, the content and the tests (with pytest's
# assertion rewriting) afresh, a tenth of the fast tier's time. __pycache__/ is ignored by git.
check check-content check-engine: export PYTHONDONTWRITEBYTECODE :=
CHECK_CONTENT := derivations src tests/test_content.py tests/test_errata.py tests/test_contract.py \
                 tests/test_reference.py tests/test_opencv.py tests/test_mathjax.py tests/test_graph.py \
                 tests/test_indices.py tests/test_checker.py tests/test_render.py

check-content: setup
	$(BIN)/python -m pytest $(FAST) $(CHECK_CONTENT)

check-engine: setup
	$(BIN)/python -m pytest $(FAST) tests $(addprefix --ignore=,$(filter tests/%,$(CHECK_CONTENT)))

# every page's blocks rendered without MkDocs (litproof.pagecheck): a page mistake in seconds, not a site build
check-pages: setup
	$(BIN)/python -m litproof pages

## lint: ruff (lint and format) over the engine, the content, the tests and the benchmarks; mypy over the engine
lint: $(PY_OK)
	$(BIN)/ruff check src derivations tests benchmarks conftest.py
	$(BIN)/ruff format --check src derivations tests benchmarks conftest.py
	$(BIN)/mypy

clean:
	rm -rf build site
