"""Depth-completion metrics, accumulated over frames so dataset totals are exact.

Scored pixels: ground truth finite, > 0 and within `max_depth` (80 m). Sky (ground truth >= 255 m,
the simulator writes 256 m) is scored on its own: the fraction of sky pixels predicted beyond
50 m. AUSE (Ilg et al. 2018) is computed over the pooled pixels of all frames, subsampled per
frame so memory stays bounded. Calibration of sigma: the share of pixels whose error lies within
1, 2 and 3 sigma (a calibrated Gaussian gives 68.3 / 95.4 / 99.7 %), and the reliability curve
behind it (observed against expected share for every central Gaussian interval).
"""

from __future__ import annotations

import numpy as np

MAX_DEPTH = 80.0
SKY_DEPTH = 255.0
SKY_FAR = 50.0
DELTAS = {"delta_1_05": 1.05, "delta_1_10": 1.10, "delta_1_25": 1.25}
WITHIN_SIGMAS = {"within_1sigma": 1.0, "within_2sigma": 2.0, "within_3sigma": 3.0}


def reliability_curve(error: np.ndarray, sigma: np.ndarray, levels: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """{expected, observed}: for each confidence level p, the share of pixels whose |error| lies within
    the central Gaussian interval of probability p (z_p sigma); a calibrated sigma lies on the diagonal."""
    from scipy.stats import norm

    expected = np.linspace(0.05, 0.95, 19) if levels is None else np.asarray(levels, dtype=np.float64)
    ratio = np.abs(np.asarray(error, dtype=np.float64).ravel()) / np.asarray(sigma, dtype=np.float64).ravel()
    if ratio.size == 0:
        raise ValueError("the reliability curve needs at least one pixel")
    z = norm.ppf(0.5 + expected / 2.0)
    observed = np.searchsorted(np.sort(ratio), z, side="right") / ratio.size
    return {"expected": expected, "observed": observed}


def sparsification_curve(error: np.ndarray, order_key: np.ndarray, fractions: np.ndarray) -> np.ndarray:
    """RMSE of the pixels left after removing the given fractions with the largest `order_key`."""
    sq = np.asarray(error, dtype=np.float64)[np.argsort(order_key, kind="stable")] ** 2
    csum = np.cumsum(sq)
    keep = np.maximum(np.round((1.0 - fractions) * len(sq)).astype(np.int64), 1)
    return np.sqrt(csum[keep - 1] / keep)


def sparsification_curves(error: np.ndarray, sigma: np.ndarray, n_fractions: int = 100) -> dict[str, np.ndarray]:
    """{fractions, by_sigma, oracle}: RMSE after removing each fraction of pixels by predicted sigma
    and by true error, normalised by the full RMSE."""
    error = np.abs(np.asarray(error, dtype=np.float64).ravel())
    sigma = np.asarray(sigma, dtype=np.float64).ravel()
    if error.shape != sigma.shape:
        raise ValueError(f"error and sigma must have the same size, got {error.size} and {sigma.size}")
    if error.size == 0:
        raise ValueError("AUSE needs at least one pixel")
    fractions = np.arange(n_fractions) / n_fractions
    full = np.sqrt(np.mean(error**2))
    if full == 0:
        zeros = np.zeros_like(fractions)
        return {"fractions": fractions, "by_sigma": zeros, "oracle": zeros}
    return {"fractions": fractions, "by_sigma": sparsification_curve(error, sigma, fractions) / full,
            "oracle": sparsification_curve(error, error, fractions) / full}


def ause(error: np.ndarray, sigma: np.ndarray, n_fractions: int = 100) -> float:
    """Area between the sparsification curves by predicted sigma and by true error (the oracle);
    0 for a perfect ranking."""
    curves = sparsification_curves(error, sigma, n_fractions)
    return float(np.trapezoid(curves["by_sigma"] - curves["oracle"], curves["fractions"]))


class DepthMetrics:
    """Sums per-pixel terms over frames; `result()` gives the dataset metrics.

    Units: rmse, mae in metres; rel and delta_* in percent; imae in 1/km.
    """

    def __init__(self, max_depth: float = MAX_DEPTH, ause_pixels_per_frame: int = 50_000, seed: int = 0):
        self.max_depth = float(max_depth)
        self.ause_pixels_per_frame = int(ause_pixels_per_frame)
        self._rng = np.random.default_rng(seed)
        self._sums = dict.fromkeys(("abs", "sq", "rel", "inv", "unc", *DELTAS, *WITHIN_SIGMAS), 0.0)
        self.n_frames = self.n_pixels = self.n_sky = self.n_sky_far = 0
        self._errors: list[np.ndarray] = []
        self._sigmas: list[np.ndarray] = []

    def scored(self, gt: np.ndarray) -> np.ndarray:
        """The pixels scored: ground truth finite, > 0 and within max_depth."""
        gt = np.asarray(gt)
        with np.errstate(invalid="ignore"):
            return np.isfinite(gt) & (gt > 0) & (gt <= self.max_depth)

    def add(self, pred: np.ndarray, sigma: np.ndarray, gt: np.ndarray) -> None:
        """Add one frame: predicted depth and sigma (metres) and ground truth (0 / NaN = none)."""
        pred, sigma, gt = (np.asarray(a, dtype=np.float64) for a in (pred, sigma, gt))
        if not pred.shape == sigma.shape == gt.shape:
            raise ValueError(f"pred, sigma and gt shapes differ: {pred.shape}, {sigma.shape}, {gt.shape}")
        scored = self.scored(gt)
        with np.errstate(invalid="ignore"):
            sky = np.isfinite(gt) & (gt >= SKY_DEPTH)
        f, s, y = pred[scored], sigma[scored], gt[scored]
        if not (np.all(np.isfinite(f)) and np.all(f > 0)):
            raise ValueError("predicted depth must be finite and > 0 wherever ground truth is scored")
        if not (np.all(np.isfinite(s)) and np.all(s > 0)):
            raise ValueError("predicted sigma must be finite and > 0 wherever ground truth is scored")
        e = f - y
        ratio = np.maximum(f / y, y / f)
        self._sums["abs"] += np.abs(e).sum()
        self._sums["sq"] += (e**2).sum()
        self._sums["rel"] += (np.abs(e) / y).sum()
        self._sums["inv"] += np.abs(1.0 / f - 1.0 / y).sum()
        self._sums["unc"] += (e**2 / s**2 + np.log(s**2)).sum()
        for key, t in DELTAS.items():
            self._sums[key] += np.count_nonzero(ratio < t)
        for key, k in WITHIN_SIGMAS.items():
            self._sums[key] += np.count_nonzero(np.abs(e) <= k * s)
        self.n_frames += 1
        self.n_pixels += int(scored.sum())
        self.n_sky += int(sky.sum())
        self.n_sky_far += int(np.count_nonzero(pred[sky] > SKY_FAR))
        pick = slice(None)
        if e.size > self.ause_pixels_per_frame:
            pick = self._rng.choice(e.size, self.ause_pixels_per_frame, replace=False)
        self._errors.append(np.abs(e[pick]).astype(np.float32))
        self._sigmas.append(s[pick].astype(np.float32))

    def curves(self) -> dict[str, np.ndarray]:
        """Sparsification curves of the pooled pixels (see sparsification_curves)."""
        if not self._errors:
            raise ValueError("no frame added")
        return sparsification_curves(np.concatenate(self._errors), np.concatenate(self._sigmas))

    def reliability(self) -> dict[str, np.ndarray]:
        """Reliability curve of the pooled pixels (see reliability_curve)."""
        if not self._errors:
            raise ValueError("no frame added")
        return reliability_curve(np.concatenate(self._errors), np.concatenate(self._sigmas))

    def result(self) -> dict:
        n = self.n_pixels
        out = {"n_frames": self.n_frames, "n_pixels": n, "n_sky_pixels": self.n_sky,
               "sky_far_fraction": self.n_sky_far / self.n_sky if self.n_sky else None}
        if n == 0:  # None rather than NaN keeps the JSON valid
            out.update(dict.fromkeys(("rmse", "mae", "rel", "imae", "l_unc", "ause", "ause_random", *DELTAS,
                                      *WITHIN_SIGMAS), None))
            return out
        sums = self._sums
        errors, sigmas = np.concatenate(self._errors), np.concatenate(self._sigmas)
        out.update(
            rmse=float(np.sqrt(sums["sq"] / n)),
            mae=float(sums["abs"] / n),
            rel=float(100.0 * sums["rel"] / n),
            imae=float(1000.0 * sums["inv"] / n),
            l_unc=float(sums["unc"] / n),
            ause=ause(errors, sigmas),
            # The same sigmas shuffled over the pixels: what an uninformative sigma scores.
            ause_random=ause(errors, self._rng.permutation(sigmas)),
        )
        out.update({key: float(100.0 * sums[key] / n) for key in (*DELTAS, *WITHIN_SIGMAS)})
        return out
