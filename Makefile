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

# ---------------------------------------------------------------------------------------------
# Retrain the bundled models from scratch (about an hour on 2 CPU cores) and score them.
# Seeds: train 11-18 (campus) and 1-8 (street) / 21-26 (kitti rig), validation 50 / 60, held-out test 100.
DCR := $(VENV)/bin/dcr
TRAIN := $(DCR) train --arch fastdepth --batch-size 8 --seed 0

.PHONY: datasets models evaluate-models

datasets: $(STAMP)
	test -f data/campus_train/manifest.json || $(DCR) dataset --out data/campus_train --rig ncd --seeds 11-18 --samples 240
	test -f data/street_train/manifest.json || $(DCR) dataset --out data/street_train --rig ncd --style street --seeds 1-8 --samples 240
	test -f data/campus_val/manifest.json || $(DCR) dataset --out data/campus_val --rig ncd --seeds 50 --samples 32
	test -f data/campus_test/manifest.json || $(DCR) dataset --out data/campus_test --rig ncd --seeds 100 --samples 48
	test -f data/kitti_train/manifest.json || $(DCR) dataset --out data/kitti_train --rig kitti --seeds 21-26 --samples 120
	test -f data/kitti_val/manifest.json || $(DCR) dataset --out data/kitti_val --rig kitti --seeds 60 --samples 16

models: datasets
	mkdir -p runs
	$(TRAIN) --stage depth --data data/campus_train --val data/campus_val --gt dense --loss rel --epochs 3 --lr-step 4 --lr 5e-4 --crop 240x320 --out runs/fastdepth_depth.pt
	$(TRAIN) --stage unc --init runs/fastdepth_depth.pt --data data/campus_train --val data/campus_val --gt accumulated --epochs 3 --lr-step 2 --lr 1e-3 --crop 240x320 --out runs/fastdepth_unc.pt
	$(TRAIN) --stage joint --init runs/fastdepth_unc.pt --data data/campus_train --val data/campus_val --gt dense --epochs 6 --lr-step 4 --lr 3e-4 --crop 240x320 --out runs/fastdepth_joint.pt
	$(TRAIN) --stage depth --init runs/fastdepth_joint.pt --data data/campus_train,data/street_train --val data/campus_val --gt dense --loss l1 --epochs 3 --lr-step 4 --lr 3e-4 --crop 240x320 --max-steps-per-epoch 40 --out runs/sky_depth.pt
	$(TRAIN) --stage joint --init runs/sky_depth.pt --data data/campus_train --val data/campus_val --gt dense --epochs 3 --lr-step 4 --lr 3e-4 --crop 240x320 --out runs/sky_joint.pt
	$(TRAIN) --stage depth --data data/kitti_train --val data/kitti_val --gt dense --loss rel --epochs 3 --lr-step 2 --lr 5e-4 --crop 192x320 --out runs/kitti_depth.pt
	$(TRAIN) --stage unc --init runs/kitti_depth.pt --data data/kitti_train --val data/kitti_val --gt dense --epochs 4 --lr-step 3 --lr 1e-3 --crop 192x320 --out runs/kitti_unc.pt
	cp runs/sky_joint.pt depth_completion_ros/models/fastdepth_unc.pt
	cp runs/kitti_unc.pt depth_completion_ros/models/fastdepth_kitti.pt

evaluate-models: $(STAMP)
	for m in default linear ipbasic prior; do $(DCR) eval-depth --model $$m --data data/campus_test --json runs/test_$$m.json; done
	for m in kitti linear ipbasic prior; do $(DCR) eval-depth --model $$m --kitti ../shared/kitti_raw_sample --json runs/kitti_real_$$m.json; done
