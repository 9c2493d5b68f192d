"""A 6-axis wrist force/torque sensor model: noise, bias drift, resolution, rate, filter, range.

Defaults follow a sensor of the paper's class (an ATI Gamma SI-65-5 on a UR arm): range ±65 N
(x, y), ±200 N (z), ±5 N·m; resolution about 1/80 N and 1/1333 N·m; sampled at 500 Hz; white noise
σ = 0.05 N per force axis and 0.0025 N·m per torque axis per sample; a bias random walk; a
first-order low-pass filter. The sensor is tared at the start of every episode, so the bias
starts at zero and drifts from there. :meth:`SensorConfig.ideal` turns every imperfection off.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from multipih._validate import as_vector, check_nonneg, check_positive, check_range


@dataclass(frozen=True)
class SensorConfig:
    """Parameters of the wrist F/T sensor model (per axis: f_x, f_y, f_z, m_x, m_y, m_z).

    Attributes:
        noise_std: white noise standard deviation per sample [N, N·m].
        bias_walk_std_per_sqrt_s: bias random-walk intensity [N/√s, N·m/√s].
        resolution: quantisation step [N, N·m]; 0 for none.
        range_abs: saturation limits |reading| [N, N·m]; a reading at the limit is a fault.
        sample_rate_hz: sampling rate [Hz]; between samples the last one is held.
        lowpass_hz: first-order low-pass cut-off [Hz]; ``None`` for no filter.
        dropout_prob: probability that a sample is lost (reads NaN) — for fault testing.
    """

    noise_std: tuple[float, ...] = (0.05, 0.05, 0.05, 0.0025, 0.0025, 0.0025)
    bias_walk_std_per_sqrt_s: tuple[float, ...] = (0.01, 0.01, 0.01, 5e-4, 5e-4, 5e-4)
    resolution: tuple[float, ...] = (1 / 80, 1 / 80, 1 / 80, 1 / 1333, 1 / 1333, 1 / 1333)
    range_abs: tuple[float, ...] = (65.0, 65.0, 200.0, 5.0, 5.0, 5.0)
    sample_rate_hz: float = 500.0
    lowpass_hz: float | None = 100.0
    dropout_prob: float = 0.0

    def __post_init__(self) -> None:
        for name in ("noise_std", "bias_walk_std_per_sqrt_s", "resolution", "range_abs"):
            v = as_vector(name, getattr(self, name), 6)
            for i, x in enumerate(v):
                if name == "range_abs":
                    check_positive(f"{name}[{i}]", x)
                else:
                    check_nonneg(f"{name}[{i}]", x)
            object.__setattr__(self, name, tuple(float(x) for x in v))
        check_positive("sample_rate_hz", self.sample_rate_hz)
        if self.lowpass_hz is not None:
            check_positive("lowpass_hz", self.lowpass_hz)
        check_range("dropout_prob", self.dropout_prob, 0.0, 1.0)

    @classmethod
    def ideal(cls) -> SensorConfig:
        """A perfect sensor: no noise, drift, quantisation or filter; sampled every step."""
        return cls(
            noise_std=(0.0,) * 6,
            bias_walk_std_per_sqrt_s=(0.0,) * 6,
            resolution=(0.0,) * 6,
            range_abs=(1e9,) * 6,
            sample_rate_hz=1e6,
            lowpass_hz=None,
        )


class SensorModel:
    """Turns the true contact wrench into what the sensor reports, one physics step at a time."""

    def __init__(self, config: SensorConfig, dt_s: float) -> None:
        self.config = config
        self.dt_s = float(dt_s)
        self._noise = np.asarray(config.noise_std)
        self._walk = np.asarray(config.bias_walk_std_per_sqrt_s) * math.sqrt(self.dt_s)
        self._res = np.asarray(config.resolution)
        self._range = np.asarray(config.range_abs)
        self._has_res = bool(np.any(self._res > 0))
        self._res_mask = self._res > 0
        self._res_all = bool(np.all(self._res_mask))
        self._res_div = np.where(self._res_mask, self._res, 1.0)
        self._lo = -self._range
        self._sat = self._range - 1e-12
        self._sat_f = tuple(self._sat.tolist())
        self._lo_f = tuple(self._lo.tolist())
        self._range_f = tuple(self._range.tolist())
        self._walk_f = tuple(self._walk.tolist())
        self._noise_f = tuple(self._noise.tolist())
        self._alpha = (
            1.0
            if config.lowpass_hz is None
            else 1.0 - math.exp(-2.0 * math.pi * config.lowpass_hz * self.dt_s)
        )
        self._sample_period = 1.0 / config.sample_rate_hz
        self.reset(np.random.default_rng(0))

    def reset(self, rng: np.random.Generator, initial: np.ndarray | None = None) -> None:
        """Start of an episode: bias zero (the sensor was tared in free space), filter state at
        ``initial`` (the true wrench now)."""
        self._rng = rng
        self._k = self._BLOCK
        self._normals = np.zeros((0, 12))
        # bias and filter state as float lists: six elementwise updates per step cost less
        # in float arithmetic than as numpy calls, with the same numbers
        self._bias = [0.0] * 6
        self._filt = [0.0] * 6 if initial is None else np.array(initial, dtype=float).tolist()
        self._offset = np.zeros(6)  # tared in free space before the episode: no offset
        self._offset_f = self._offset.tolist()
        self._hist = np.zeros((max(1, round(self.TARE_WINDOW_S / self.dt_s)), 6))
        self._n_hist = 0
        self._held = self._quantise(np.array(self._filt) - self._offset)
        self._since_sample = math.inf

    TARE_WINDOW_S = 0.25

    def tare(self) -> None:
        """Zero the sensor: its mean over the last 0.25 s becomes its zero.

        A real sensor's bias command averages a short window; taring on one sample would
        freeze that sample's noise into every later reading. Hold still, out of contact, for
        the whole window before asking.
        """
        n = min(self._n_hist, len(self._hist))
        self._offset = self._hist[:n].mean(axis=0) if n else np.array(self._filt)
        self._offset_f = self._offset.tolist()

    def _quantise(self, w: np.ndarray) -> np.ndarray:
        """To the resolution, rounding half to even (``np.rint`` is ``np.round`` here)."""
        if self._has_res:
            r = self._res_div
            q = np.rint(w / r)
            q *= r
            w = q if self._res_all else np.where(self._res_mask, q, w)
        return w

    _BLOCK = 1024

    def _draw(self) -> np.ndarray:
        """Standard normals for (bias walk, noise), drawn in blocks (one draw per step is slow)."""
        if self._k >= self._BLOCK:
            self._normals = self._rng.standard_normal((self._BLOCK, 12))
            self._k = 0
        row = self._normals[self._k]
        self._k += 1
        return row

    def update(self, wrench_true: np.ndarray) -> None:
        """Advance one physics step with the true wrench (sensor frame)."""
        # per axis, in float arithmetic (elementwise IEEE operations: the numbers of the
        # vector form  bias += walk·z₁;  noisy = (w + bias) + noise·z₂;  filt += α·(noisy − filt))
        z = self._draw().tolist()
        bias, filt, walk, noise, alpha = (
            self._bias,
            self._filt,
            self._walk_f,
            self._noise_f,
            self._alpha,
        )
        noisy = [0.0] * 6
        for i, w in enumerate(wrench_true.tolist()):
            b = bias[i] + walk[i] * z[i]
            bias[i] = b
            x = (w + b) + noise[i] * z[6 + i]
            noisy[i] = x
            filt[i] = filt[i] + alpha * (x - filt[i])
        self._hist[self._n_hist % len(self._hist)] = noisy
        self._n_hist += 1
        self._since_sample += self.dt_s
        if self._since_sample >= self._sample_period - 1e-12:
            self._since_sample = 0.0
            if self.config.dropout_prob > 0 and self._rng.random() < self.config.dropout_prob:
                self._held = np.full(6, np.nan)
            else:
                # np.clip(filt − offset, −range, range): max, then min (NaN stays NaN)
                v = [
                    min(max(f - o, lo), hi)
                    for f, o, lo, hi in zip(
                        filt, self._offset_f, self._lo_f, self._range_f, strict=True
                    )
                ]
                self._held = self._quantise(np.array(v))

    @property
    def reading(self) -> np.ndarray:
        """The last sample (a copy)."""
        return self._held.copy()

    @property
    def held(self) -> np.ndarray:
        """The last sample itself (no copy; read it, do not keep or change it)."""
        return self._held

    def saturated_now(self) -> bool:
        """``saturated(held)``, in float comparisons (NaN compares False, as in numpy)."""
        return any(abs(x) >= s for x, s in zip(self._held.tolist(), self._sat_f, strict=True))

    def saturated(self, reading: np.ndarray) -> bool:
        return bool((np.abs(reading) >= self._sat).any())
