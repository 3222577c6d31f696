"""Sigma calibration: the network's sigma made the spread of its depth errors, fitted on validation data.

A network trained with L_unc ranks its errors well but need not size them: the bundled models' sigma
held 95-97 % of the errors within 1 sigma, so the map's rho gate (sigma_p <= rho sigma(d)) rejected
good pixels, most of all at range. The errors are heavy-tailed and their spread depends on depth, so
one scale cannot fit them. Per band of predicted depth, a monotone piecewise-linear map takes the
predicted sigma to the `level` quantile of |error| of the validation pixels with that sigma (the
quantile a Gaussian's 1 sigma holds: 68.3 %). Monotone keeps the network's ranking within a band.
(Split further by whether the lidar brackets a pixel, the ranking across the groups got worse: AUSE
0.128 against 0.109 on the campus test world. The heavy tails are the map's to reject, see
pipeline.trusted_pixels.)
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from numba import njit, prange

from ..sensors.sigma import linear_sigma

BAND_EDGES_M = (0.0, 5.0, 10.0, 20.0, 50.0)  # the bands eval-depth reports; beyond 50 m the last band's map
GAUSSIAN_1SIGMA = 0.6827
BINS_PER_BAND = 12
MIN_PIXELS_PER_BIN = 200


def band_labels(edges=BAND_EDGES_M) -> list[str]:
    return [f"{a:g}-{b:g} m" for a, b in zip(edges[:-1], edges[1:])]


def band_index(depth: np.ndarray, edges=BAND_EDGES_M) -> np.ndarray:
    """The band of each predicted depth; depths beyond the last edge fall in the last band."""
    return np.clip(np.searchsorted(np.asarray(edges[1:-1]), depth, side="right"), 0, len(edges) - 2)


@njit(cache=True, nogil=True, inline="always")
def calibrated_log_sigma(depth, log_sigma, inner_edges, log_x, log_ratio, counts):
    """log calibrated sigma of one pixel (SigmaCalibration.tables): its band's log(calibrated /
    predicted) interpolated in log sigma, flat beyond the end knots."""
    band = 0
    if depth != depth:  # NaN: the last band, as np.searchsorted places it
        band = len(inner_edges)
    while band < len(inner_edges) and depth >= inner_edges[band]:
        band += 1
    n = counts[band]
    x, r = log_x[band], log_ratio[band]
    if log_sigma <= x[0]:
        return log_sigma + r[0]
    if log_sigma >= x[n - 1]:
        return log_sigma + r[n - 1]
    j = 1
    while x[j] < log_sigma:
        j += 1
    return log_sigma + r[j - 1] + (r[j] - r[j - 1]) * (log_sigma - x[j - 1]) / (x[j] - x[j - 1])


@njit(cache=True, nogil=True, parallel=True)
def _apply(depth, sigma, inner_edges, log_x, log_ratio, counts, out):
    """SigmaCalibration.apply per pixel (one pass on every core; numpy's masks per band and float64
    interpolation took 13 ms of a 62 ms completion step at 848x480)."""
    for i in prange(len(depth)):
        out[i] = np.exp(calibrated_log_sigma(depth[i], np.log(max(np.float64(sigma[i]), 1e-6)),
                                             inner_edges, log_x, log_ratio, counts))


@dataclass(frozen=True)
class SigmaCalibration:
    """Per depth band, knots (predicted sigma -> calibrated sigma), both increasing; applied by
    interpolation in log sigma, constant ratio beyond the end knots."""

    band_edges: tuple
    sigma_knots: tuple  # per band: predicted sigma at the knots (metres)
    calibrated_knots: tuple  # per band: calibrated sigma at the knots (metres)
    level: float
    fitted_on: str

    def __post_init__(self):
        if len(self.sigma_knots) != len(self.band_edges) - 1 or len(self.calibrated_knots) != len(self.sigma_knots):
            raise ValueError(f"sigma calibration needs one knot list per band ({len(self.band_edges) - 1}), "
                             f"got {len(self.sigma_knots)} and {len(self.calibrated_knots)}")
        for x, y in zip(self.sigma_knots, self.calibrated_knots):
            x, y = np.asarray(x), np.asarray(y)
            if x.size == 0 or x.shape != y.shape or not (np.all(x > 0) and np.all(y > 0)):
                raise ValueError("sigma calibration knots must be positive and paired")
            if np.any(np.diff(x) <= 0) or np.any(np.diff(y) < 0):
                raise ValueError("sigma calibration knots must increase")

    def apply(self, depth: np.ndarray, sigma: np.ndarray) -> np.ndarray:
        """Calibrated sigma (float32, the shape of `sigma`) for predicted depth and sigma: per band,
        log(calibrated / predicted) interpolated in log sigma, flat beyond the end knots."""
        depth = np.ascontiguousarray(depth, dtype=np.float32)
        sigma = np.ascontiguousarray(sigma, dtype=np.float32)
        if depth.shape != sigma.shape:
            raise ValueError(f"depth and sigma differ in shape: {depth.shape} and {sigma.shape}")
        out = np.empty_like(sigma)
        _apply(depth.reshape(-1), sigma.reshape(-1), *self.tables(), out.reshape(-1))
        return out

    def tables(self) -> tuple:
        """(inner band edges, log knots, log(calibrated / predicted) at them, knots per band) as the
        numba kernels take them; a band's unused knots lie beyond all."""
        knots = max(len(x) for x in self.sigma_knots)
        log_x = np.full((len(self.sigma_knots), knots), np.inf)
        log_ratio = np.zeros_like(log_x)
        for b, (x, y) in enumerate(zip(self.sigma_knots, self.calibrated_knots)):
            log_x[b, :len(x)] = np.log(x)
            log_ratio[b, :len(x)] = np.log(y) - np.log(x)
        counts = np.array([len(x) for x in self.sigma_knots], np.int64)
        return np.asarray(self.band_edges[1:-1], np.float64), log_x, log_ratio, counts

    def to_dict(self) -> dict:
        return {k: (list(map(list, v)) if k.endswith("knots") else list(v) if k == "band_edges" else v)
                for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, values: dict) -> "SigmaCalibration":
        try:
            return cls(tuple(float(e) for e in values["band_edges"]),
                       tuple(tuple(float(v) for v in knots) for knots in values["sigma_knots"]),
                       tuple(tuple(float(v) for v in knots) for knots in values["calibrated_knots"]),
                       float(values["level"]), str(values["fitted_on"]))
        except (KeyError, TypeError) as exc:
            raise ValueError(f"malformed sigma calibration: {exc!r}") from exc


def fit_calibration(depth: np.ndarray, sigma: np.ndarray, error: np.ndarray, fitted_on: str,
                    level: float = GAUSSIAN_1SIGMA, edges=BAND_EDGES_M) -> SigmaCalibration:
    """Fit on pooled validation pixels: predicted depth and sigma, and |error| against the truth.

    Per band the pixels are split into bins of equal count by predicted sigma; each bin's knot maps its
    median sigma to the `level` quantile of its |error|, made monotone by isotonic regression (weighted
    by bin size). A band with too few pixels for two bins takes one scale fitted on all its pixels, or
    on all the pixels if it has too few for that."""
    from scipy.optimize import isotonic_regression

    if not 0.0 < level < 1.0:
        raise ValueError(f"level must lie in (0, 1), got {level}")
    depth, sigma, error = (np.asarray(a, dtype=np.float64).ravel() for a in (depth, sigma, error))
    if not depth.size == sigma.size == error.size or depth.size < MIN_PIXELS_PER_BIN:
        raise ValueError(f"fitting a sigma calibration needs at least {MIN_PIXELS_PER_BIN} paired pixels, "
                         f"got {depth.size}, {sigma.size}, {error.size}")
    error = np.abs(error)
    overall = np.quantile(error / sigma, level)
    bands = band_index(depth, edges)
    xs, ys = [], []
    for b in range(len(edges) - 1):
        s, e = sigma[bands == b], error[bands == b]
        n_bins = min(BINS_PER_BAND, s.size // MIN_PIXELS_PER_BIN)
        if n_bins < 2:
            scale = np.quantile(e / s, level) if s.size >= MIN_PIXELS_PER_BIN else overall
            xs.append((1.0,))
            ys.append((float(scale),))
            continue
        order = np.argsort(s, kind="stable")
        chunks = np.array_split(order, n_bins)
        x = np.array([np.median(s[c]) for c in chunks])
        y = np.array([np.quantile(e[c], level) for c in chunks])
        y = isotonic_regression(y, weights=np.array([len(c) for c in chunks], dtype=np.float64)).x
        keep = np.concatenate([[True], np.diff(x) > 0])  # tied medians (a clamped sigma) share one knot
        xs.append(tuple(float(v) for v in x[keep]))
        ys.append(tuple(float(max(v, 1e-4)) for v in y[keep]))
    return SigmaCalibration(tuple(float(e) for e in edges), tuple(xs), tuple(ys), float(level), fitted_on)


class BandStats:
    """Per band of predicted depth: the share of pixels, the share within 1, 2 and 3 sigma (where the
    error is known), the share that passes the map's rho gate, sigma <= rho sigma(d) with the linear
    model `sigma_model` (the map's defaults unless given), and the share whose error is within rho
    sigma(d): what a sigma that knew every error could let through the gate. Depths beyond
    `max_range` are not integrated and not counted."""

    def __init__(self, rho: float = 2.0, max_range: float = 50.0, edges=BAND_EDGES_M, sigma_model=linear_sigma):
        self.rho, self.max_range, self.edges, self.sigma_model = float(rho), float(max_range), edges, sigma_model
        n = len(edges) - 1
        self.pixels = np.zeros(n, np.int64)
        self.scored = np.zeros(n, np.int64)
        self.within = np.zeros((3, n), np.int64)
        self.passing = np.zeros(n, np.int64)
        self.fitting = np.zeros(n, np.int64)

    def add(self, depth: np.ndarray, sigma: np.ndarray, error: np.ndarray | None = None) -> None:
        depth, sigma = (np.asarray(a, dtype=np.float64).ravel() for a in (depth, sigma))
        with np.errstate(invalid="ignore"):
            inside = np.isfinite(depth) & (depth > 0) & (depth <= self.max_range)
        depth, sigma = depth[inside], sigma[inside]
        bands = band_index(depth, self.edges)
        n = len(self.edges) - 1
        self.pixels += np.bincount(bands, minlength=n)
        bound = self.rho * self.sigma_model(depth)
        if error is not None:
            error = np.abs(np.asarray(error, dtype=np.float64).ravel()[inside])
            self.scored += np.bincount(bands, minlength=n)
            for k in range(3):
                self.within[k] += np.bincount(bands, weights=error <= (k + 1) * sigma, minlength=n).astype(np.int64)
            self.fitting += np.bincount(bands, weights=error <= bound, minlength=n).astype(np.int64)
        self.passing += np.bincount(bands, weights=sigma <= bound, minlength=n).astype(np.int64)

    def result(self) -> dict:
        total = max(int(self.pixels.sum()), 1)
        rows = {}
        for b, label in enumerate(band_labels(self.edges)):
            n, m = int(self.pixels[b]), int(self.scored[b])
            share = (lambda count: None if n == 0 else float(100.0 * count / n))
            within = (lambda count: None if m == 0 else float(100.0 * count / m))
            rows[label] = {"pixels": n, "share_pct": float(100.0 * n / total),
                           "within_1sigma": within(self.within[0, b]), "within_2sigma": within(self.within[1, b]),
                           "within_3sigma": within(self.within[2, b]), "pass_rho": share(self.passing[b]),
                           "within_gate": within(self.fitting[b])}
        return rows
