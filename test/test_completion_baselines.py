"""Classical baselines of depth_completion_ros.completion."""

import numpy as np
import pytest

from depth_completion_ros.completion.baselines import IPBasic, LinearInterpolation
from depth_completion_ros.sensors.sigma import linear_sigma


def ring_pattern(h, w, spacing, depth_fn):
    """Sparse depth on every `spacing`-th row (like lidar rings), from depth_fn(u, v)."""
    v, u = np.mgrid[:h, :w].astype(float)
    sparse = np.zeros((h, w), np.float32)
    rows = slice(spacing // 2, None, spacing)
    sparse[rows] = depth_fn(u, v)[rows]
    return sparse


def test_linear_interpolation_reproduces_a_plane():
    h, w = 48, 64
    plane = lambda u, v: 2.0 + 0.01 * u + 0.02 * v  # noqa: E731
    rng = np.random.default_rng(0)
    sparse = np.zeros((h, w), np.float32)
    pick = rng.random((h, w)) < 0.05
    pick[[0, 0, -1, -1], [0, -1, 0, -1]] = True  # corners: the hull covers the whole image
    v, u = np.mgrid[:h, :w].astype(float)
    sparse[pick] = plane(u, v)[pick]
    depth, sigma = LinearInterpolation().complete(np.zeros((h, w), np.uint8), sparse)
    np.testing.assert_allclose(depth, plane(u, v), rtol=1e-5)
    np.testing.assert_allclose(sigma, linear_sigma(depth))


def test_linear_interpolation_uses_nearest_outside_the_hull():
    sparse = ring_pattern(40, 30, 10, lambda u, v: 3.0 + 0.1 * v)  # rows 5, 15, 25, 35
    depth, _ = LinearInterpolation().complete(np.zeros((40, 30), np.uint8), sparse)
    v = np.arange(5.0, 36.0)[:, None]
    np.testing.assert_allclose(depth[5:36], np.broadcast_to(3.0 + 0.1 * v, (31, 30)), rtol=1e-5)
    np.testing.assert_allclose(depth[:5], 3.5, rtol=1e-6)  # above the top ring: its depth
    np.testing.assert_allclose(depth[36:], 6.5, rtol=1e-6)  # below the bottom ring


def test_ipbasic_fills_a_constant_surface_exactly():
    sparse = ring_pattern(60, 80, 12, lambda u, v: np.full_like(u, 7.5))
    depth, sigma = IPBasic().complete(np.zeros((60, 80), np.uint8), sparse)
    np.testing.assert_allclose(depth, 7.5, rtol=1e-5)
    np.testing.assert_allclose(sigma, linear_sigma(7.5))


def test_ipbasic_prefers_the_nearer_surface_and_keeps_far_returns():
    # A near object (4 m) in front of a far wall (150 m, beyond IP-Basic's usual 100 m cap).
    sparse = ring_pattern(60, 80, 6, lambda u, v: np.where((u > 30) & (u < 50), 4.0, 150.0))
    depth, _ = IPBasic().complete(np.zeros((60, 80), np.uint8), sparse)
    assert np.all(depth > 0)
    assert np.median(depth[:, 35:45]) == pytest.approx(4.0, rel=1e-3)
    assert np.median(depth[:, :20]) == pytest.approx(150.0, rel=1e-3)


@pytest.mark.parametrize("method", [LinearInterpolation(), IPBasic()])
def test_baselines_refuse_bad_input(method):
    image = np.zeros((10, 10), np.uint8)
    with pytest.raises(ValueError, match="no returns|at least 3"):
        method.complete(image, np.zeros((10, 10), np.float32))
    with pytest.raises(ValueError, match="grey uint8"):
        method.complete(np.zeros((10, 10, 3), np.uint8), np.ones((10, 10), np.float32))
    with pytest.raises(ValueError, match="finite and >= 0"):
        method.complete(image, -np.ones((10, 10), np.float32))
