# make verify | site | serve. litproof (with MkDocs) must be installed in the Python you run;
# MathJax, which renders every formula at build time, is installed from package-lock.json.

LITPROOF ?= litproof
MKDOCS   ?= mkdocs

.PHONY: verify site serve clean

node_modules/.installed: package.json package-lock.json
	npm ci --no-audit --no-fund --loglevel=error
	touch $@

## verify: check every claim, print the summary, write build/report.json
verify:
	$(LITPROOF) verify

## site: build site/ under --strict
site: node_modules/.installed
	$(MKDOCS) build --strict

## serve: build and serve the site at http://127.0.0.1:8000, rebuilding on every edit
serve: node_modules/.installed
	$(MKDOCS) serve --strict --dev-addr 127.0.0.1:8000

clean:
	rm -rf build site
