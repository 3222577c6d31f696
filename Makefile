# Two commands set everything up on a fresh machine: `make demo` and `make test`.
# Both (re)create .venv from the pinned requirements when it is missing or stale.

PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp
DEMO_BAG ?= bags/demo

.PHONY: venv demo test clean-demo

$(STAMP): requirements.txt setup.py setup.cfg package.xml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $(STAMP)

venv: $(STAMP)

demo: $(STAMP)
	rm -rf $(DEMO_BAG)
	$(VENV)/bin/dcr simulate --out $(DEMO_BAG) --rig ncd --seed 7 --duration 10
	@echo "demo: bag in $(DEMO_BAG), ground truth in $(DEMO_BAG)/ground_truth, sensors in $(DEMO_BAG)/contact_sheet.png"

test: $(STAMP)
	$(PY) -m pytest test -q

clean-demo:
	rm -rf $(DEMO_BAG)
