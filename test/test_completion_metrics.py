"""Losses, metrics and the sigma model of depth_completion_ros.completion, on hand-computed values."""

import math

import numpy as np
import pytest
import torch

from depth_completion_ros.completion.losses import (l1_loss, l2_loss, laplace_uncertainty_loss, log_l1_loss, rel_loss,
                                                    uncertainty_loss)
from depth_completion_ros.completion.metrics import DepthMetrics, ause, reliability_curve, sparsification_curves
from depth_completion_ros.sensors.sigma import linear_sigma

# Four scored pixels plus one without ground truth (0) and one NaN: only the first four count.
PRED = [2.0, 4.0, 10.8, 20.0, 7.0, 3.0]
GT = [1.0, 5.0, 10.0, 20.0, 0.0, float("nan")]
SIGMA = [1.0, 2.0, 0.5, 0.1, 1.0, 1.0]


def test_losses_by_hand():
    f, y = torch.tensor(PRED), torch.tensor(GT)
    log_var = torch.log(torch.tensor(SIGMA) ** 2)
    # |y - f| = 1, 1, 0.8, 0
    assert rel_loss(f, y).item() == pytest.approx((1 / 1 + 1 / 5 + 0.8 / 10 + 0) / 4)
    assert l1_loss(f, y).item() == pytest.approx(2.8 / 4)
    assert log_l1_loss(f, y).item() == pytest.approx((math.log(2) + math.log(5 / 4) + math.log(1.08) + 0) / 4, rel=1e-5)
    assert l2_loss(f, y).item() == pytest.approx((1 + 1 + 0.64) / 4)
    expected_unc = (1 / 1 + math.log(1)) + (1 / 4 + math.log(4)) + (0.64 / 0.25 + math.log(0.25)) + (0 + math.log(0.01))
    assert uncertainty_loss(f, log_var, y).item() == pytest.approx(expected_unc / 4, rel=1e-5)
    r8 = 2 * math.sqrt(2)
    expected_laplace = ((r8 * 1 / 1 + math.log(1)) + (r8 * 1 / 2 + math.log(4)) + (r8 * 0.8 / 0.5 + math.log(0.25))
                        + (0 + math.log(0.01)))
    assert laplace_uncertainty_loss(f, log_var, y).item() == pytest.approx(expected_laplace / 4, rel=1e-5)


def test_laplace_uncertainty_loss_is_least_at_the_errors_standard_deviation():
    """For Laplace errors of standard deviation s the loss over sigma is least at sigma = s, where the
    Gaussian L_unc, fitted to the same errors, also lands; on errors with a heavy tail (a few gross ones)
    the Gaussian sigma follows the tail, the Laplace one much less."""
    rng = np.random.default_rng(0)
    y = torch.full((200_000,), 10.0)
    sigmas = torch.linspace(0.05, 3.0, 400)

    def best(loss, errors):
        f = y + torch.tensor(errors, dtype=torch.float32)
        return float(sigmas[torch.argmin(torch.stack([loss(f, torch.full_like(y, math.log(s ** 2)), y) for s in sigmas]))])

    laplace = rng.laplace(0.0, 0.5 / math.sqrt(2), len(y))
    assert best(laplace_uncertainty_loss, laplace) == pytest.approx(0.5, abs=0.02)
    assert best(uncertainty_loss, laplace) == pytest.approx(0.5, abs=0.02)
    heavy = np.where(rng.random(len(y)) < 0.02, rng.normal(0.0, 5.0, len(y)), rng.normal(0.0, 0.2, len(y)))
    # standard deviation sqrt(0.02 * 25 + 0.98 * 0.04) = 0.73; sqrt(2) E|e| = 0.33
    assert best(uncertainty_loss, heavy) == pytest.approx(0.73, abs=0.03)
    assert best(laplace_uncertainty_loss, heavy) == pytest.approx(0.33, abs=0.03)


def test_losses_have_finite_gradients_and_survive_no_valid_pixel():
    f = torch.tensor(PRED, requires_grad=True)
    log_var = torch.zeros(len(PRED), requires_grad=True)
    y = torch.tensor(GT)
    (rel_loss(f, y) + log_l1_loss(f, y) + l1_loss(f, y) + l2_loss(f, y) + uncertainty_loss(f, log_var, y)
     + laplace_uncertainty_loss(f, log_var, y)).backward()
    assert torch.all(torch.isfinite(f.grad)) and torch.all(torch.isfinite(log_var.grad))
    assert f.grad[4] == 0 and f.grad[5] == 0, "pixels without ground truth must not pull"
    empty = rel_loss(f, torch.zeros(len(PRED)))
    assert empty.item() == 0.0 and empty.requires_grad


def test_log_l1_keeps_pulling_a_sky_underestimate_where_rel_saturates():
    sky = torch.tensor([256.0])
    for loss, still_pulls in ((rel_loss, False), (log_l1_loss, True)):
        near, nearer = (loss(torch.tensor([d]), sky).item() for d in (20.0, 10.0))
        assert (nearer - near > 0.5) == still_pulls, loss.__name__


def test_sparsification_curves_by_hand():
    error = np.array([3.0, 0.0, 4.0, 0.0])  # full RMSE 2.5
    curves = sparsification_curves(error, sigma=np.array([0.1, 0.2, 0.3, 0.4]), n_fractions=4)
    np.testing.assert_allclose(curves["fractions"], [0, 0.25, 0.5, 0.75])
    # By sigma: drop error 0, then 4, then 0 -> RMSE of [3, 0, 4], [3, 0], [3].
    np.testing.assert_allclose(curves["by_sigma"], np.sqrt([25 / 4, 25 / 3, 9 / 2, 9]) / 2.5)
    np.testing.assert_allclose(curves["oracle"], np.sqrt([25 / 4, 9 / 3, 0, 0]) / 2.5)


def test_metrics_by_hand():
    m = DepthMetrics()
    # Extra pixels: beyond 80 m (not scored), sky predicted far (60 m) and near (30 m).
    pred = np.array(PRED + [85.0, 60.0, 30.0])
    gt = np.array(GT + [90.0, 256.0, 256.0])
    sigma = np.array(SIGMA + [1.0, 1.0, 1.0])
    m.add(pred.reshape(3, 3), sigma.reshape(3, 3), gt.reshape(3, 3))
    r = m.result()
    assert r["n_frames"] == 1 and r["n_pixels"] == 4 and r["n_sky_pixels"] == 2
    assert r["sky_far_fraction"] == pytest.approx(0.5)
    assert r["mae"] == pytest.approx(0.7)
    assert r["rmse"] == pytest.approx(math.sqrt(2.64 / 4))
    assert r["rel"] == pytest.approx(100 * 1.28 / 4)
    # |1/f - 1/y| = 0.5, 0.05, 0.8/108, 0 per metre; x1000 for 1/km.
    assert r["imae"] == pytest.approx(1000 * (0.5 + 0.05 + 0.8 / 108) / 4)
    # max(f/y, y/f) = 2, 1.25, 1.08, 1
    assert r["delta_1_05"] == pytest.approx(25.0)
    assert r["delta_1_10"] == pytest.approx(50.0)
    assert r["delta_1_25"] == pytest.approx(50.0)
    expected_unc = 1 + (0.25 + math.log(4)) + (2.56 + math.log(0.25)) + math.log(0.01)
    assert r["l_unc"] == pytest.approx(expected_unc / 4)
    # |error| / sigma = 1, 0.5, 1.6, 0: three within 1 sigma (the boundary counts), all within 2.
    assert r["within_1sigma"] == pytest.approx(75.0)
    assert r["within_2sigma"] == pytest.approx(100.0) and r["within_3sigma"] == pytest.approx(100.0)


def test_accumulator_totals_are_exact_over_frames():
    rng = np.random.default_rng(0)
    gt = rng.uniform(1, 70, (2, 20, 30))
    pred = gt * rng.uniform(0.8, 1.2, gt.shape)
    sigma = rng.uniform(0.1, 2, gt.shape)
    gt[1, :15] = 0  # the second frame has fewer valid pixels: a mean of means would be wrong
    per_frame = DepthMetrics()
    for k in range(2):
        per_frame.add(pred[k], sigma[k], gt[k])
    pooled = DepthMetrics()
    pooled.add(pred.reshape(40, 30), sigma.reshape(40, 30), gt.reshape(40, 30))
    a, b = per_frame.result(), pooled.result()
    assert a["n_frames"] == 2 and b["n_frames"] == 1 and a["n_pixels"] == b["n_pixels"] == 600 + 150
    for key in ("rmse", "mae", "rel", "imae", "delta_1_05", "delta_1_10", "delta_1_25", "l_unc", "ause"):
        assert a[key] == pytest.approx(b[key], rel=1e-6), key


def test_ause_by_hand():
    error = np.array([1.0, 2.0, 3.0, 4.0])
    full = math.sqrt(30 / 4)
    # Sigma ranking the errors backwards removes the smallest errors first.
    backwards = np.array([4.0, 3.0, 2.0, 1.0])
    by_sigma = [full, math.sqrt(29 / 3), math.sqrt(25 / 2), 4.0]
    oracle = [full, math.sqrt(14 / 3), math.sqrt(5 / 2), 1.0]
    gap = [(s - o) / full for s, o in zip(by_sigma, oracle)]
    expected = 0.25 * (gap[0] / 2 + gap[1] + gap[2] + gap[3] / 2)
    assert ause(error, backwards, n_fractions=4) == pytest.approx(expected)
    assert ause(error, error * 3 + 1, n_fractions=4) == 0.0


def test_ause_zero_for_oracle_and_positive_for_shuffled_sigma():
    rng = np.random.default_rng(1)
    error = rng.exponential(1.0, 5000)
    assert ause(error, error) == 0.0
    assert ause(error, rng.permutation(error)) > 0.2


def test_metrics_refuse_bad_predictions():
    m = DepthMetrics()
    with pytest.raises(ValueError, match="shapes differ"):
        m.add(np.ones((2, 2)), np.ones((2, 2)), np.ones((2, 3)))
    with pytest.raises(ValueError, match="depth must be finite and > 0"):
        m.add(np.zeros((2, 2)), np.ones((2, 2)), np.ones((2, 2)))
    with pytest.raises(ValueError, match="sigma must be finite and > 0"):
        m.add(np.ones((2, 2)), np.zeros((2, 2)), np.ones((2, 2)))
    assert DepthMetrics().result()["rmse"] is None


def test_linear_sigma_clamps():
    np.testing.assert_allclose(linear_sigma([0.0, 0.5, 2.0, 3.0, 100.0]), [0.06, 0.06, 0.104, 0.156, 0.20], rtol=1e-6)
    assert linear_sigma(np.ones((2, 3))).dtype == np.float32
    with pytest.raises(ValueError, match="sigma_min"):
        linear_sigma(1.0, sigma_min=0.3, sigma_max=0.2)


def test_a_gaussian_with_known_sigma_is_calibrated_and_a_doubled_sigma_is_not():
    rng = np.random.default_rng(0)
    gt = rng.uniform(2.0, 30.0, (4, 250, 200))
    sigma = rng.uniform(0.05, 1.0, gt.shape)
    pred = gt + sigma * rng.standard_normal(gt.shape)
    m = DepthMetrics()
    for frame in range(len(gt)):
        m.add(np.maximum(pred[frame], 0.01), sigma[frame], gt[frame])
    r = m.result()
    assert r["within_1sigma"] == pytest.approx(68.27, abs=0.5)
    assert r["within_2sigma"] == pytest.approx(95.45, abs=0.3)
    assert r["within_3sigma"] == pytest.approx(99.73, abs=0.1)
    curve = m.reliability()
    np.testing.assert_allclose(curve["observed"], curve["expected"], atol=0.01)
    too_large = reliability_curve(pred - gt, 2 * sigma, levels=[0.6827])
    # A sigma twice too large holds 95.45 % of the errors inside its 68.27 % interval.
    assert too_large["observed"][0] == pytest.approx(0.9545, abs=0.005)
