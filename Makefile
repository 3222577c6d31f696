# Two commands set everything up on a fresh machine: `make demo` and `make test`.
# Both (re)create .venv from the pinned requirements when it is missing or stale.

PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp
DCR := $(VENV)/bin/dcr
DEMO_BAG ?= bags/demo_maths3cam

.PHONY: venv demo experiments test clean-demo

$(STAMP): requirements.txt setup.py setup.cfg package.xml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check -r requirements.txt
	$(PY) -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e .
	touch $(STAMP)

venv: $(STAMP)

# The main job on the built-in default, as a robot runs it: simulate a three-camera campus bag (40 s,
# seed 301), run the ROS graph on it (separate processes, real DDS, lockstep replay) for raw 16, raw 64
# and completed depth, plan the narrow passage through the planner's service, score and report in
# out/demo/report.md. A second run reuses the bag and every finished graph run.
demo: $(STAMP)
	$(DCR) demo --out out/demo --bag $(DEMO_BAG)

# Every table and figure of the paper on held-out data (about an hour on 2 cores): reports/experiments.md.
experiments: $(STAMP)
	$(DCR) experiments --out reports

test: $(STAMP)
	$(PY) -m pytest test -q

clean-demo:
	rm -rf $(DEMO_BAG) out/demo

# ---------------------------------------------------------------------------------------------
# Retrain the bundled models from scratch (about an hour on 2 CPU cores once the datasets exist),
# train the paper's schemes and score everything.
# Seeds: train 11-18 (campus) and 1-8 (street) / 21-26 (kitti rig), validation 50 / 60, held-out test 100.
TRAIN := $(DCR) train --arch fastdepth --seed 0
# Crops keep the full image height: shorter crops teach FastDepth*'s image-wide receptive field to
# lean on the crop's top and bottom borders, and on full frames it then does worse than its prior.
CAMPUS_CROP := --batch-size 3 --crop 480x512
CAMPUS := --data data/campus_train --val data/campus_val $(CAMPUS_CROP)

.PHONY: datasets models paper-schemes evaluate-models

data/%/manifest.json: | $(STAMP)
	$(DCR) dataset --out data/$* $(DATASET_$*)
DATASET_campus_train := --rig ncd --seeds 11-18 --samples 240
DATASET_street_train := --rig ncd --style street --seeds 1-8 --samples 240
DATASET_campus_val := --rig ncd --seeds 50 --samples 32
DATASET_campus_test := --rig ncd --seeds 100 --samples 48
DATASET_kitti_train := --rig kitti --seeds 21-26 --samples 120
DATASET_kitti_val := --rig kitti --seeds 60 --samples 16
DATASETS := $(foreach d,campus_train street_train campus_val campus_test kitti_train kitti_val,data/$(d)/manifest.json)

datasets: $(DATASETS)

# default: log-L1 depth on campus + street frames, then sigma on campus (the unc stage). A joint
# stage after it is worse on validation (see the model card), so the bundle stops here.
# fast: the same recipe at half width (MobileNet's alpha 0.5: a quarter of the multiply-adds), for
# two-core CPUs that cannot complete the full width at the cameras' rate.
CAMPUS_DEPTH := --stage depth --data data/campus_train,data/street_train --val data/campus_val $(CAMPUS_CROP) --gt dense --loss logl1 --epochs 8 --max-steps-per-epoch 100 --lr 5e-4 --lr-step 6
WIDTH_default :=
WIDTH_fast := --width 0.5
runs/default_depth.pt runs/fast_depth.pt: runs/%_depth.pt: $(DATASETS)
	$(TRAIN) $(WIDTH_$*) $(CAMPUS_DEPTH) --out $@
runs/default_unc.pt runs/fast_unc.pt: runs/%_unc.pt: runs/%_depth.pt
	$(TRAIN) --stage unc --init $< $(CAMPUS) --gt dense --epochs 4 --lr 1e-3 --lr-step 3 --out $@

# The paper's schemes with its losses and the same number of depth steps (400): "vKITTI rel" depth on
# the street domain then "NCD unc" on campus accumulated lidar, and the campus-only equivalent.
runs/street_rel.pt: $(DATASETS)
	$(TRAIN) --stage depth --data data/street_train --val data/campus_val $(CAMPUS_CROP) --gt dense --loss rel --epochs 5 --lr 5e-4 --lr-step 4 --out $@
runs/street_rel_campus_unc.pt: runs/street_rel.pt
	$(TRAIN) --stage unc --init $< $(CAMPUS) --gt accumulated --epochs 4 --lr 1e-3 --lr-step 3 --out $@
runs/campus_rel.pt: $(DATASETS)
	$(TRAIN) --stage depth $(CAMPUS) --gt dense --loss rel --epochs 5 --lr 5e-4 --lr-step 4 --out $@
runs/campus_rel_campus_unc.pt: runs/campus_rel.pt
	$(TRAIN) --stage unc --init $< $(CAMPUS) --gt accumulated --epochs 4 --lr 1e-3 --lr-step 3 --out $@

KITTI := --data data/kitti_train --val data/kitti_val --batch-size 3 --crop 375x512
runs/kitti_depth.pt: $(DATASETS)
	$(TRAIN) --stage depth $(KITTI) --gt dense --loss logl1 --epochs 10 --lr 5e-4 --lr-step 7 --out $@
runs/kitti_unc.pt: runs/kitti_depth.pt
	$(TRAIN) --stage unc --init $< $(KITTI) --gt dense --epochs 4 --lr 1e-3 --lr-step 3 --out $@

# The paper's real-data uncertainty stage ("vKITTI rel + NCD unc"): the depth from simulation frozen,
# sigma trained on real KITTI frames 0-19 of ../shared against their held-out rings with a Laplace
# likelihood, the epoch and this recipe chosen on frames 20-29 (see the model card); frames 30-39 are
# the test nothing was trained or chosen on.
KITTI_REAL := ../shared/kitti_raw_sample
data/kitti_real_train/manifest.json data/kitti_real_val/manifest.json data/kitti_real_test/manifest.json: data/kitti_real_%/manifest.json: | $(STAMP)
	$(DCR) dataset-kitti --raw $(KITTI_REAL) --frames $(KITTI_REAL_FRAMES_$*) --out data/kitti_real_$*
KITTI_REAL_FRAMES_train := 0-19
KITTI_REAL_FRAMES_val := 20-29
KITTI_REAL_FRAMES_test := 30-39
runs/kitti_real_unc.pt: runs/kitti_unc.pt data/kitti_real_train/manifest.json data/kitti_real_val/manifest.json
	$(TRAIN) --stage unc --init $< --data data/kitti_real_train --val data/kitti_real_val --gt depth64 --unc-loss laplace --batch-size 2 --crop 375x512 --epochs 48 --lr 1e-3 --lr-step 36 --out $@

# Sigma calibrated on the validation splits only (campus seed 50; real KITTI frames 20-29): per band of
# predicted depth, sigma is made the 68.3 % quantile of |error| (what a Gaussian 1 sigma holds).
runs/default_calibrated.pt runs/fast_calibrated.pt: runs/%_calibrated.pt: runs/%_unc.pt data/campus_val/manifest.json
	$(DCR) calibrate-sigma --model $< --data data/campus_val --out $@ --json runs/$*_calibration.json
runs/kitti_calibrated.pt: runs/kitti_real_unc.pt data/kitti_real_val/manifest.json
	$(DCR) calibrate-sigma --model $< --data data/kitti_real_val --gt depth64 --out $@ --json runs/kitti_calibration.json

# Each bundled model's int8 twin for OpenVINO (NNCF), its activation ranges calibrated on training
# frames only; `auto` measures it and takes it where it is the fastest and matches float32.
models: runs/default_calibrated.pt runs/fast_calibrated.pt runs/kitti_calibrated.pt data/kitti_real_train/manifest.json
	cp runs/default_calibrated.pt depth_completion_ros/models/fastdepth_unc.pt
	cp runs/fast_calibrated.pt depth_completion_ros/models/fastdepth_fast.pt
	cp runs/kitti_calibrated.pt depth_completion_ros/models/fastdepth_kitti.pt
	$(DCR) quantize --model default --data data/campus_train --frames 32
	$(DCR) quantize --model fast --data data/campus_train --frames 32
	$(DCR) quantize --model kitti --data data/kitti_real_train --gt depth64 --frames 16 --check-frames 4

paper-schemes: runs/street_rel_campus_unc.pt runs/campus_rel_campus_unc.pt

evaluate-models: $(DATASETS) data/kitti_real_test/manifest.json
	for m in default fast linear ipbasic prior runs/street_rel_campus_unc.pt runs/campus_rel_campus_unc.pt; do \
	  case $$m in runs/*) test -e $$m || continue;; esac; \
	  $(DCR) eval-depth --model $$m --data data/campus_test --json runs/test_$$(basename $$m .pt).json --plot runs/test_$$(basename $$m .pt).png; done
	for m in kitti runs/kitti_unc.pt linear ipbasic prior; do \
	  case $$m in runs/*) test -e $$m || continue;; esac; \
	  $(DCR) eval-depth --model $$m --data data/kitti_real_test --gt depth64 --json runs/kitti_real_test_$$(basename $$m .pt).json --plot runs/kitti_real_test_$$(basename $$m .pt).png; done
