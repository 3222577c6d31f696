"""Probabilistic depth completion (Tao et al. 2022): networks, losses, training, inference,
classical baselines and metrics. Submodules that need torch import it themselves, so the
numpy-only parts (sigma, metrics, baselines) stay light."""
