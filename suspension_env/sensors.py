"""What a real vehicle measures: suspension-stroke LVDTs, body accelerometers and IMU rate gyros.

Each sensor works on a batch: the true signal has shape ``n_channels`` (an int ``N`` or a tuple
such as ``(n_envs, 4)``), every noise sample comes from the ``numpy.random.Generator`` passed to
``measure`` — or from standard-normal samples drawn beforehand (the envs draw a whole episode's
at reset, so a batch of environments each keeps its own random stream) — and ``noise_scale``
multiplies the documented default noise (1 = default, 0 = ideal sensor), the env's
``sensor_noise`` argument. The Generator is drawn from whatever the scale, so the random stream
(and therefore the road and everything else drawn after it) does not depend on ``noise_scale``.

Sources
-------
* Ahn et al. 2023 section 2.2 and Fig. 5 step (1): the rear mount deflection is measured by an LVDT
  with additive sensor noise ``v`` (eq 38), and the rear relative velocity is obtained by
  differentiating the measured deflection through a low-pass filter.
* Sohn et al. 2004 introduction and conclusions: one sprung-mass accelerometer per quarter car.
* Jeong et al. 2022 section II.C: sprung-mass vertical acceleration, suspension stroke (LVDT or
  laser) and its filtered derivative, roll and pitch rates from an IMU (outputs eqs 23–25, 38,
  48–49).

None of the papers states noise levels or filter corners; the defaults below are stated
assumptions, justified where they are defined.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from suspension_env.constants import STANDARD_GRAVITY_M_S2  # for µg conversions
from suspension_env.validation import check_nonnegative, check_positive

Array = np.ndarray


#: LVDT noise std (m). Assumption: 0.1 mm ≈ 0.05 % of the ±100 mm range of a suspension-travel
#: LVDT with a 16-bit-class acquisition chain; small against the millimetre-to-centimetre
#: strokes of ISO 8608 roads, large enough that the differentiated rate needs its filter.
LVDT_NOISE_STD_M = 1.0e-4
#: Corner of the first-order low-pass on the differentiated stroke (Hz). Assumption: 20 Hz sits
#: above the sprung/unsprung modes of the three plants (car wheel hop √((k_s+k_t)/m_u)/2π ≈
#: 13 Hz with Jeong et al. 2022 Table 1; cabin and body modes of seeds 000/001 lower), so phase lag
#: at the 1–2 Hz body modes is < 6°, and below the 50 Hz Nyquist frequency of the 100 Hz control
#: loop so that the filter still removes the noise the differentiation amplifies.
LVDT_CUTOFF_HZ = 20.0
#: Accelerometer noise density (m/s²/√Hz). Assumption: 300 µg/√Hz, the order of automotive and
#: consumer MEMS accelerometers (≈ 0.021 m/s² std at 100 Hz sampling, ~2 % of the 1.2 m/s² RMS
#: cabin acceleration of Ahn et al. 2023 Table 4).
ACCELEROMETER_NOISE_DENSITY = 300.0e-6 * STANDARD_GRAVITY_M_S2
#: Gyroscope noise density (rad/s/√Hz). Assumption: 0.01 °/s/√Hz, the order of MEMS IMU rate
#: gyros (≈ 1.2e-3 rad/s std at 100 Hz sampling).
GYROSCOPE_NOISE_DENSITY = math.radians(0.01)


def _shape(n_channels: int | tuple[int, ...]) -> tuple[int, ...]:
    dims = (n_channels,) if not isinstance(n_channels, tuple) else n_channels
    for d in dims:
        if isinstance(d, bool) or not isinstance(d, int | np.integer) or d < 1:
            raise ValueError(
                f"n_channels must be an integer >= 1 or a tuple of them, got {n_channels!r}"
            )
    return tuple(int(d) for d in dims)


NoiseSource = np.random.Generator | ArrayLike


def _standard_normal(rng: NoiseSource, shape: tuple[int, ...]) -> Array:
    """Standard-normal samples of ``shape``: drawn from a Generator, or given (checked)."""
    if isinstance(rng, np.random.Generator):
        return rng.standard_normal(shape)
    if rng is None or isinstance(rng, str | bytes):
        raise ValueError(f"rng must be a numpy.random.Generator or an array of standard normal "
                         f"samples of shape {shape}, got {type(rng).__name__}")
    samples = np.asarray(rng, dtype=float)
    if samples.shape != shape or not np.all(np.isfinite(samples)):
        raise ValueError(f"rng samples must be a finite array of shape {shape}, got shape "
                         f"{samples.shape}")
    return samples


def _row_mask(mask: ArrayLike | None, shape: tuple[int, ...]) -> Array:
    """Boolean mask over the leading (environment) axis; ``None`` selects every row."""
    if mask is None:
        return np.ones(shape[0], dtype=bool)
    m = np.asarray(mask, dtype=bool)
    if m.shape != shape[:1]:
        raise ValueError(f"mask must have shape {shape[:1]}, got {m.shape}")
    return m


def _as_signal(name: str, x: ArrayLike, shape: tuple[int, ...]) -> Array:
    arr = np.asarray(x, dtype=float)
    if arr.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {arr.shape}")
    return arr


def white_noise_std(noise_density: float, dt_s: float) -> float:
    """Per-sample standard deviation of white noise of one-sided density ``noise_density``.

    A sensor whose anti-alias filter band-limits its output to the Nyquist frequency
    ``1 / (2 dt)`` gives ``σ = density · √(1 / (2 dt))`` (unit of the density times √Hz).
    """
    check_nonnegative("noise_density", noise_density)
    check_positive("dt_s", dt_s)
    return noise_density * math.sqrt(0.5 / dt_s)


def lowpass_derivative_coefficients(cutoff_hz: float, dt_s: float) -> tuple[float, float]:
    """Discrete first-order low-pass derivative, ``H(s) = s ω_c / (s + ω_c)``, by prewarped Tustin.

    Returns ``(gain, pole)`` of the recursion ``v[k] = pole · v[k−1] + gain · (y[k] − y[k−1])``
    with ``t = tan(π f_c dt)``, ``gain = 2t / ((1 + t) dt)`` (1/s) and ``pole = (1 − t)/(1 + t)``.

    Why this discretisation: the bilinear map keeps the filter stable for any corner below
    Nyquist and, prewarped, puts the −3 dB corner exactly at ``cutoff_hz``; its response at
    frequency f is the analogue one at the warped frequency ``Ω = (2/dt) tan(π f dt)``
    (``Ω/ω − 1`` = 0.13 % at 2 Hz, 1.3 % at 6 Hz for dt = 0.01 s). First order is enough:
    the LVDT noise is white and the derivative turns it into noise rising with f, which one pole
    turns flat again above ``f_c``; a second pole would add phase lag in the 10–15 Hz wheel-hop
    band that the controllers feed back. With ``f_c = 1/(4 dt)`` the filter reduces to the plain
    backward difference (pole 0).
    """
    check_positive("dt_s", dt_s)
    nyquist = 0.5 / dt_s
    check_positive("cutoff_hz", cutoff_hz)
    if cutoff_hz >= nyquist:
        raise ValueError(
            f"cutoff_hz must lie in (0, {nyquist}) (below Nyquist for dt_s = {dt_s}), "
            f"got {cutoff_hz!r}"
        )
    t = math.tan(math.pi * cutoff_hz * dt_s)
    return 2.0 * t / ((1.0 + t) * dt_s), (1.0 - t) / (1.0 + t)


class LVDT:
    """Suspension-stroke LVDT with additive white noise and a low-pass-filtered derivative.

    ``y = x + noise_scale · σ · n`` with ``n ~ N(0, 1)`` per sample and channel (Ahn et al. 2023 eq
    38), and the stroke rate ``v`` from ``y`` through :func:`lowpass_derivative_coefficients`
    (Ahn et al. 2023 Fig. 5 step 1, Jeong et al. 2022 section II.C).

    Parameters
    ----------
    noise_std_m : float
        Noise standard deviation (m) at ``noise_scale = 1``; default :data:`LVDT_NOISE_STD_M`.
    cutoff_hz : float
        Corner of the derivative's low-pass (Hz), below ``1 / (2 dt_s)``; default
        :data:`LVDT_CUTOFF_HZ`.
    dt_s : float
        Sampling period (s), the env's ``control_dt``.
    n_channels : int or tuple of int
        Shape of the deflection array passed to :meth:`measure`.
    noise_scale : float
        Multiplier of ``noise_std_m`` (≥ 0; 0 = noiseless).

    Notes
    -----
    After construction or :meth:`reset`, the first sample primes the differentiator (previous
    sample = first sample, rate 0): a constant stroke then reads as zero rate instead of a step
    from zero.
    """

    def __init__(
        self,
        noise_std_m: float = LVDT_NOISE_STD_M,
        cutoff_hz: float = LVDT_CUTOFF_HZ,
        *,
        dt_s: float = 0.01,
        n_channels: int | tuple[int, ...] = 1,
        noise_scale: float = 1.0,
    ) -> None:
        check_nonnegative("noise_std_m", noise_std_m)
        check_nonnegative("noise_scale", noise_scale)
        self.gain_per_s, self.pole = lowpass_derivative_coefficients(cutoff_hz, dt_s)
        self.noise_std_m = float(noise_std_m)
        self.cutoff_hz = float(cutoff_hz)
        self.dt_s = float(dt_s)
        self.noise_scale = float(noise_scale)
        self.shape = _shape(n_channels)
        self._y_prev = np.zeros(self.shape)
        self._rate = np.zeros(self.shape)
        self._primed = np.zeros(self.shape[0], dtype=bool)

    def reset(self, mask: ArrayLike | None = None) -> None:
        """Forget the filter state (of the rows selected by ``mask`` over the leading axis, all by
        default); the next sample of those rows primes the differentiator."""
        rows = _row_mask(mask, self.shape)
        self._y_prev[rows] = 0.0
        self._rate[rows] = 0.0
        self._primed[rows] = False

    def measure(
        self, deflection_m: ArrayLike, rng: NoiseSource, mask: ArrayLike | None = None
    ) -> tuple[Array, Array]:
        """Sample the stroke.

        Parameters
        ----------
        deflection_m : array_like, shape ``n_channels``
            True suspension deflection (m).
        rng : numpy.random.Generator or array_like
            Source of the noise (one standard normal per channel, drawn even when
            ``noise_scale = 0``), or those standard normal samples, shape ``n_channels``.
        mask : array_like of bool, optional
            Rows (leading axis) whose filter state this sample advances; the others are read
            without being changed (all rows by default).

        Returns
        -------
        deflection_measured : numpy.ndarray
            Noisy deflection (m).
        rate_estimate : numpy.ndarray
            Low-pass-filtered derivative of the noisy deflection (m/s).
        """
        x = _as_signal("deflection_m", deflection_m, self.shape)
        rows = _row_mask(mask, self.shape)
        y = x + (self.noise_scale * self.noise_std_m) * _standard_normal(rng, self.shape)
        fresh = (~self._primed).reshape(-1, *(1,) * (len(self.shape) - 1))
        y_prev = np.where(fresh, y, self._y_prev)
        rate = self.pole * self._rate + self.gain_per_s * (y - y_prev)
        self._y_prev[rows] = y[rows]
        self._rate[rows] = rate[rows]
        self._primed[rows] = True
        return y, rate


class _WhiteNoiseSensor:
    """Additive white noise of a given density, sampled every ``dt_s``; stateless."""

    def __init__(
        self,
        noise_density: float,
        *,
        dt_s: float,
        n_channels: int | tuple[int, ...],
        noise_scale: float,
    ) -> None:
        check_nonnegative("noise_scale", noise_scale)
        self.noise_std = white_noise_std(noise_density, dt_s)
        self.noise_density = float(noise_density)
        self.dt_s = float(dt_s)
        self.noise_scale = float(noise_scale)
        self.shape = _shape(n_channels)

    def reset(self, mask: ArrayLike | None = None) -> None:
        """No filter state; present so every sensor can be reset alike."""
        _row_mask(mask, self.shape)

    def _measure(self, name: str, x: ArrayLike, rng: NoiseSource) -> Array:
        true = _as_signal(name, x, self.shape)
        return true + (self.noise_scale * self.noise_std) * _standard_normal(rng, self.shape)


class Accelerometer(_WhiteNoiseSensor):
    """Sprung-mass (body or cabin) accelerometer: ``a + noise_scale · σ · n``.

    Measures the dynamic acceleration about static equilibrium (gravity already removed, as in
    the plants' outputs); ``σ = noise_density · √(1 / (2 dt_s))`` (:func:`white_noise_std`).

    Parameters
    ----------
    noise_density : float
        m/s²/√Hz at ``noise_scale = 1``; default :data:`ACCELEROMETER_NOISE_DENSITY`
        (300 µg/√Hz, 0.0208 m/s² std at dt = 0.01 s).
    dt_s : float
        Sampling period (s).
    n_channels : int or tuple of int
        Shape of the acceleration array.
    noise_scale : float
        Multiplier of the noise (≥ 0; 0 = ideal).
    """

    def __init__(
        self,
        noise_density: float = ACCELEROMETER_NOISE_DENSITY,
        *,
        dt_s: float = 0.01,
        n_channels: int | tuple[int, ...] = 1,
        noise_scale: float = 1.0,
    ) -> None:
        super().__init__(noise_density, dt_s=dt_s, n_channels=n_channels, noise_scale=noise_scale)

    def measure(self, acceleration_m_s2: ArrayLike, rng: NoiseSource) -> Array:
        """Return the measured acceleration (m/s²), shape ``n_channels``."""
        return self._measure("acceleration_m_s2", acceleration_m_s2, rng)


class Gyroscope(_WhiteNoiseSensor):
    """IMU rate gyro for body roll and pitch rates (Jeong et al. 2022 eqs 48–49):
    ``ω + scale · σ · n``.

    Parameters
    ----------
    noise_density : float
        rad/s/√Hz at ``noise_scale = 1``; default :data:`GYROSCOPE_NOISE_DENSITY`
        (0.01 °/s/√Hz, 1.23e-3 rad/s std at dt = 0.01 s).
    dt_s : float
        Sampling period (s).
    n_channels : int or tuple of int
        Shape of the rate array, e.g. ``(N, 2)`` for roll and pitch.
    noise_scale : float
        Multiplier of the noise (≥ 0; 0 = ideal).
    """

    def __init__(
        self,
        noise_density: float = GYROSCOPE_NOISE_DENSITY,
        *,
        dt_s: float = 0.01,
        n_channels: int | tuple[int, ...] = 1,
        noise_scale: float = 1.0,
    ) -> None:
        super().__init__(noise_density, dt_s=dt_s, n_channels=n_channels, noise_scale=noise_scale)

    def measure(self, rate_rad_s: ArrayLike, rng: NoiseSource) -> Array:
        """Return the measured angular rates (rad/s), shape ``n_channels``."""
        return self._measure("rate_rad_s", rate_rad_s, rng)
