"""The steering test bench as a linear model: parameters and frequency responses.

Sign convention of the recordings: a force is the force the rack exerts on the linear
actuator, so a virtual spring reads ``force_ref = k_virt * rack_position``.

Physics (SI inside; the YAML names carry units):

- the actuator's moving mass ``m`` is joined to the rack by the load cell, so the cell reads
  ``f_meas = f_mot + m * x_ddot`` (it must also accelerate the mass);
- the actuator's force loop makes ``f_mot = G_L(s) exp(-s tau) f_ref``, with
  ``G_L = w_L^2 / (s^2 + 2 zeta w_L s + w_L^2)``;
- in a guidance sweep the steering-wheel actuator imposes the rack position x through the
  steering gear, ``dx/d(delta) = ratio(delta)``, with the universal joints' error twice per
  revolution: ``ratio = i0 (1 + e cos(2 (delta - phi))) + 3 p delta^2``;
- in a feedback sweep the rack is held by the steering, a spring-damper ``k_s, c_s``
  (steering-wheel side held): ``f_meas = -(k_s x + c_s x_dot)``;
- the bench's real-time controller runs every 125 us: reference ``f_ref = k_virt (x + t_dc x_dot)
  - m_c a_est`` (delay compensation t_dc, inertia compensation m_c; in docs/calibrate-bench.md's words the
  compensation "adds m_c a_est" to the force on the rack, which has the opposite sign), where
  ``a_est = s K_D / (1 + s T_D)`` applied to ``ratio(delta) * delta_dot``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace

import numpy as np

from ..errors import InputError

CONTROLLER_PERIOD = 125e-6
T_D = 1.25e-3
K_D = 1.0


@dataclass(frozen=True)
class BenchModel:
    """A steering test bench (SI units)."""

    moving_mass: float = 200.0  # kg
    loop_frequency: float = 35.0  # Hz, natural frequency of the force loop
    loop_damping: float = 0.7
    delay: float = 6e-3  # s, the force loop's transport delay
    steering_stiffness: float = 100e3  # N/m, rack held by the steering (feedback sweeps)
    steering_damping: float = 1500.0  # N s/m
    ratio: float = 8e-3  # m per steering-wheel rad (i0)
    gimbal_error: float = 0.03  # relative amplitude of the twice-per-revolution error
    gimbal_phase: float = 0.0  # rad
    progressive: float = 0.0  # m/rad^3 (p)
    period: float = CONTROLLER_PERIOD  # s, the real-time controller's sample time
    T_D: float = T_D  # s, acceleration-estimate filter
    K_D: float = K_D

    def rack(self, delta: np.ndarray) -> np.ndarray:
        """Rack position (m) at steering angle ``delta`` (rad), zero at delta = 0."""
        d = np.asarray(delta, float)
        e, ph = self.gimbal_error, self.gimbal_phase
        return self.ratio * (d + 0.5 * e * (np.sin(2 * (d - ph)) + math.sin(2 * ph))) + self.progressive * d**3

    def ratio_at(self, delta: np.ndarray) -> np.ndarray:
        """dx/d(delta) (m/rad)."""
        d = np.asarray(delta, float)
        return self.ratio * (1 + self.gimbal_error * np.cos(2 * (d - self.gimbal_phase))) + 3 * self.progressive * d**2

    def ratio_slope(self, delta: np.ndarray) -> np.ndarray:
        """d^2x/d(delta)^2 (m/rad^2)."""
        d = np.asarray(delta, float)
        return -2 * self.ratio * self.gimbal_error * np.sin(2 * (d - self.gimbal_phase)) + 6 * self.progressive * d


# YAML name, attribute, factor from the YAML unit to SI
YAML_FIELDS = (
    ("moving_mass_kg", "moving_mass", 1.0),
    ("loop_frequency_Hz", "loop_frequency", 1.0),
    ("loop_damping", "loop_damping", 1.0),
    ("delay_ms", "delay", 1e-3),
    ("steering_stiffness_N_per_mm", "steering_stiffness", 1e3),
    ("steering_damping_N_s_per_mm", "steering_damping", 1e3),
    ("ratio_mm_per_rad", "ratio", 1e-3),
    ("gimbal_error", "gimbal_error", 1.0),
    ("gimbal_phase_deg", "gimbal_phase", math.pi / 180),
    ("progressive_mm_per_rad3", "progressive", 1e-3),
    ("controller_period_us", "period", 1e-6),
    ("ic_filter_T_D_ms", "T_D", 1e-3),
    ("ic_filter_K_D", "K_D", 1.0),
)


def bench_from_yaml(doc: dict | None, where: str) -> BenchModel:
    """A BenchModel from a ``bench`` mapping in YAML units; missing keys take the defaults."""
    doc = doc or {}
    if not isinstance(doc, dict):
        raise InputError(f"{where}: must be a mapping of bench parameters")
    known = {name for name, _, _ in YAML_FIELDS}
    unknown = sorted(set(doc) - known)
    if unknown:
        raise InputError(f"{where}: key '{unknown[0]}': not a bench parameter (known: {', '.join(sorted(known))})")
    vals = {}
    for name, attr, scale in YAML_FIELDS:
        if name in doc:
            v = doc[name]
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise InputError(f"{where}: key '{name}': a number expected, not {v!r}")
            vals[attr] = float(v) * scale
    m = replace(BenchModel(), **vals)
    for attr in ("moving_mass", "loop_frequency", "loop_damping", "period", "T_D"):
        if getattr(m, attr) <= 0:
            name = next(n for n, a, _ in YAML_FIELDS if a == attr)
            raise InputError(f"{where}: key '{name}': must be positive")
    if m.delay < 0:
        raise InputError(f"{where}: key 'delay_ms': must not be negative")
    return m


def bench_to_yaml(m: BenchModel) -> dict:
    """A bench model as YAML numbers under their unit-carrying names."""
    d = asdict(m)
    return {name: float(d[attr] / scale) for name, attr, scale in YAML_FIELDS}


assert {f.name for f in fields(BenchModel)} == {a for _, a, _ in YAML_FIELDS}


def loop(m: BenchModel, f: np.ndarray) -> np.ndarray:
    """The force loop with its delay, G_L(j w) exp(-j w tau), at frequencies ``f`` (Hz)."""
    s = 2j * math.pi * np.asarray(f, float)
    wl = 2 * math.pi * m.loop_frequency
    # the controller holds its output for one period: half a period more delay
    return wl**2 / (s**2 + 2 * m.loop_damping * wl * s + wl**2) * np.exp(-s * (m.delay + 0.5 * m.period))


def accel_filter(m: BenchModel, f: np.ndarray) -> np.ndarray:
    """a_est / x_ddot: the filter s K_D / (1 + s T_D) applied to the velocity estimate."""
    s = 2j * math.pi * np.asarray(f, float)
    return m.K_D / (1 + s * m.T_D)


def g_ff_model(m: BenchModel, f: np.ndarray, k_virt: float, mass_c: float = 0.0, t_dc: float = 0.0) -> np.ndarray:
    """G_FF(j w) = f_meas / x of a guidance sweep with compensation (m_c, t_dc); k_virt in N/m."""
    w = 2 * math.pi * np.asarray(f, float)
    ref = k_virt * (1 + 1j * w * t_dc) + mass_c * w**2 * accel_filter(m, f)
    return loop(m, f) * ref - m.moving_mass * w**2


def g_ff_jacobian(m: BenchModel, f: np.ndarray, k_virt: float, mass_c: float = 0.0, t_dc: float = 0.0) -> np.ndarray:
    """d G_FF / d (moving_mass, loop_frequency, loop_damping, delay) at frequencies ``f``: one column per
    parameter (SI, loop_frequency in Hz), the exact derivative of :func:`g_ff_model`."""
    f = np.asarray(f, float)
    w = 2 * math.pi * f
    s = 1j * w
    wl, z = 2 * math.pi * m.loop_frequency, m.loop_damping
    den = s**2 + 2 * z * wl * s + wl**2
    lr = loop(m, f) * (k_virt * (1 + 1j * w * t_dc) + mass_c * w**2 * accel_filter(m, f))
    d_wl = lr * (2 / wl - (2 * z * s + 2 * wl) / den)
    return np.column_stack([-(w**2) + 0j, 2 * math.pi * d_wl, -lr * 2 * wl * s / den, -s * lr])


def g_fb_model(m: BenchModel, f: np.ndarray) -> np.ndarray:
    """G_FB(j w) = f_meas / f_ref of a feedback sweep (rack held by the steering's spring-damper)."""
    s = 2j * math.pi * np.asarray(f, float)
    hold = m.steering_stiffness + m.steering_damping * s
    return loop(m, f) * hold / (m.moving_mass * s**2 + hold)
