"""Recording sets with one effect hidden in them, from the independent reference (tests/support/reference_effects.py).

The rig is G-CART-like (the example's motor, 5:1 chain, 4096-count encoder, 200 Hz logs,
0.02 V voltage noise); the load and the effect's magnitude vary with the seed, within what
a real steering column shows, not exaggerated.
"""

import math

import numpy as np

from steerid.simulation.plan import SimExperiment, SimSet
from steerid.io.models import read_model
from steerid.models.params import Model
from support import CONFIGS
from support.reference_effects import ref_params, ref_simulate

CPR = 4096
EFFECT_NAMES = (
    "dead-time",
    "current-limit",
    "inductance",
    "backlash",
    "stribeck",
    "asymmetric-friction",
    "asymmetric-viscous",
    "constant-load",
    "centering-spring",
    "compliance",
)

# open-loop voltage sequences: steps of both signs at several levels, a mixed one, a slow one near break-away
SEQUENCES = {
    "ol-06V": [[0, 0.2], [6, 1.5], [0, 0.6], [-6, 1.5], [0, 0.6]],
    "ol-08V": [[0, 0.2], [8, 1.1], [0, 0.6], [-8, 1.1], [0, 0.6]],
    "ol-12V": [[0, 0.2], [12, 0.8], [0, 0.6], [-12, 0.8], [0, 0.6]],
    "ol-16V": [[0, 0.2], [16, 0.6], [0, 0.6], [-16, 0.6], [0, 0.6]],
    "ol-20V": [[0, 0.2], [20, 0.5], [0, 0.6], [-20, 0.5], [0, 0.6]],
    "ol-mixed": [[0, 0.2], [9, 0.6], [-5, 0.9], [14, 0.4], [0, 0.5], [-18, 0.4], [0, 0.5]],
    "ol-slow": [[0, 0.2], [6.5, 1.2], [0, 0.6], [-6.5, 1.2], [0, 0.6], [7, 0.8], [0, 0.5]],
}


def motor() -> Model:
    """The true motor (constants only, no drive effects), as a motor file would give it."""
    return Model(read_model(CONFIGS / "example-model.yaml").motor, gear_ratio=5.0)


# magnitudes of the hidden effects: these sets (not exaggerated, a G-CART-like column), and the wider ranges
# of the whole reference sets (tests/support/reference_sets.py)
HIDDEN_RANGES = {
    "delay": (0.006, 0.015),
    "L_over_R": (0.004, 0.008),
    "backlash": (0.08, 0.2),
    "ts_ratio": (1.3, 1.6),
    "ws": (1.0, 3.0),
    "load": (0.2, 0.4),
    "center": (-10, 10),
}
WHOLE_RANGES = {
    "delay": (0.006, 0.024),
    "L_over_R": (0.002, 0.025),
    "backlash": (0.05, 0.6),
    "ts_ratio": (1.3, 2.5),
    "ws": (0.5, 5.0),
    "load": (0.2, 0.6),
    "center": (-30, 30),
}


SESSION_S = 240.0  # a whole set's session, GAP_S between its experiments (tests/support/reference_sets.py)
GAP_S = 10.0  # between two experiments of a session whose friction drifts


def tones(kw: dict, eid: str) -> dict:
    """A disturbance's three tones for log ``eid`` (0.3-3 Hz, random phases), drawn from the log's id and the
    plant's amplitude: a new torque in every log, never repeating; {} without a disturbance."""
    import zlib

    a = float(kw.get("dist_a", 0.0))
    if a == 0.0:
        return {}
    rng = np.random.default_rng([zlib.crc32(eid.encode()), int(a * 1e9)])
    out = {}
    for i in (1, 2, 3):
        out[f"dist_f{i}"] = 2 * math.pi * float(rng.uniform(0.3, 3.0))
        out[f"dist_p{i}"] = float(rng.uniform(0, 2 * math.pi))
    return out


class Clock:
    """A session's clock: each experiment starts GAP_S after the one before it ended (``at``: id -> start, s)."""

    def __init__(self):
        self.t, self.at = 0.0, {}

    def start(self, eid: str, duration: float) -> float:
        """The session time experiment ``eid`` of ``duration`` seconds starts at (the clock then moves on)."""
        t = self.at[eid] = self.t
        self.t += duration + GAP_S
        return t

    def stamped(self, exps) -> tuple:
        """The experiments with their ``started_at`` (ISO 8601, from 2026-03-10T09:00:00Z)."""
        import datetime as dt
        from dataclasses import replace

        t0 = dt.datetime(2026, 3, 10, 9, 0, 0, tzinfo=dt.timezone.utc)
        return tuple(
            replace(
                e,
                keys={
                    **e.keys,
                    "started_at": (t0 + dt.timedelta(seconds=self.at[e.id])).isoformat().replace("+00:00", "Z"),
                },
            )
            for e in exps
        )


def hide(names: list[str], rng, p: dict, ranges: dict, gear: float = 5.0) -> tuple[dict, float, float]:
    """Put the effects ``names`` into the reference parameters ``p`` (ref_params names, changed in place)
    with magnitudes drawn from ``ranges``; returns (their true parameters, dead time, reference step)."""
    truth: dict[str, float] = {}
    delay, h = 0.0, 4e-6
    Tc_tot = p["Tcm"] + p["Tcl_pos"]
    for effect in names:
        if effect == "dead-time":
            delay = truth["delay"] = float(rng.uniform(*ranges["delay"]))
        elif effect == "current-limit":
            p["ilim"] = truth["current_limit"] = float(rng.uniform(3.0, 5.0))
        elif effect == "inductance":
            p["L"] = truth["inductance"] = float(rng.uniform(*ranges["L_over_R"]) * p["R"])
        elif effect == "backlash":
            p["bodies"], p["gap"] = 2, float(rng.uniform(*ranges["backlash"]))
            truth["backlash"] = p["gap"]
            h = 2e-6
        elif effect == "stribeck":
            Ts = Tc_tot * float(rng.uniform(*ranges["ts_ratio"]))
            p["Ts_extra"], p["ws"] = Ts - Tc_tot, float(rng.uniform(*ranges["ws"]))
            truth["static_friction"], truth["stribeck_speed"] = Ts, p["ws"]
        elif effect == "asymmetric-friction":
            pos, neg = Tc_tot * float(rng.uniform(1.15, 1.3)), Tc_tot * float(rng.uniform(0.75, 0.9))
            p["Tcl_pos"], p["Tcl_neg"] = pos - p["Tcm"], neg - p["Tcm"]
            truth["coulomb_pos"], truth["coulomb_neg"] = pos, neg
        elif effect == "asymmetric-viscous":
            b_tot = p["bm"] + p["bl"]
            pos, neg = b_tot * float(rng.uniform(1.2, 1.4)), b_tot * float(rng.uniform(0.6, 0.8))
            p["bl"], p["bl_neg"] = pos - p["bm"], neg - p["bm"]
            truth["viscous_pos"], truth["viscous_neg"] = pos, neg
        elif effect == "constant-load":
            p["load"] = truth["load"] = float(rng.choice([-1, 1]) * rng.uniform(*ranges["load"]) * Tc_tot)
        elif effect == "centering-spring":
            p["k"] = truth["stiffness"] = float(rng.uniform(0.3, 0.6) * Tc_tot / 20.0)
            p["x0"] = truth["center"] = float(rng.uniform(*ranges["center"]))
        elif effect == "cogging":
            p["cog"], p["ncog"] = float(rng.uniform(0.3, 0.5)) * Tc_tot, 6.0
            truth["cogging_torque"], truth["cogging_period"], truth["cogging_phase"] = p["cog"], 2 * math.pi / 6, 0.0
        elif effect == "gravity":
            p["grav"], p["gn"], p["gz"] = float(rng.uniform(0.5, 1.0)) * Tc_tot, 1.0 / gear, float(rng.uniform(-1, 1))
            truth["gravity_torque"], truth["zero_angle"] = p["grav"], p["gz"]
        elif effect == "tight-spot":  # beyond the registry: a tight spot of extra Coulomb friction
            p["spot_h"] = float(rng.uniform(0.6, 1.2)) * Tc_tot
            p["spot_w"] = float(rng.uniform(3.0, 8.0)) / 2.0  # (3-8 rad of travel: about two widths)
            p["spot_c"] = float(rng.uniform(*ranges["center"])) * 0.5
            truth["height"], truth["center"], truth["width"] = p["spot_h"], p["spot_c"], p["spot_w"]
        elif effect == "quadratic-drag":  # beyond the registry: drag c w|w|, c w_top^2 = 1-2x the viscous torque
            b_tot = p["bm"] + p["bl"]
            w_top = 20.0 * p["kt"] / p["R"] / (b_tot + p["kt"] * p["kg"] / p["R"])  # 20 V steady, no drag
            p["drag2"] = truth["coefficient"] = float(rng.uniform(1.0, 2.0)) * b_tot / w_top
        elif effect == "position-torque":  # beyond the registry: a * tanh((theta - c) / w), no registry shape
            p["ptq_a"] = truth["amplitude"] = float(rng.uniform(0.3, 0.6)) * Tc_tot
            p["ptq_c"] = truth["center"] = float(rng.uniform(*ranges["center"])) * 0.5
            p["ptq_w"] = truth["width"] = float(rng.uniform(3.0, 6.0))
        elif effect == "session-drift":  # beyond the registry: the column's friction drifting 20-50 % (either way)
            share = float(rng.choice([-1, 1]) * rng.uniform(0.2, 0.5))  # over the whole session
            p["sdrift"] = truth["drift_rate"] = share * Tc_tot / SESSION_S
        elif effect == "disturbance":  # outside the registry and the library: a random torque, new in every log
            p["dist_a"] = truth["amplitude"] = float(rng.uniform(0.4, 0.6)) * Tc_tot
        elif effect == "drift":  # not in the registry: diagnose must not name a cause for it
            p["drift"] = float(rng.uniform(0.3, 0.45))
        elif effect == "compliance":
            jred = p["Jm"] * p["Jl"] / (p["Jm"] + p["Jl"])
            kc = (2 * math.pi * float(rng.uniform(12.0, 25.0))) ** 2 * jred
            p["bodies"], p["kc"] = 1, kc
            p["dc"] = 2 * float(rng.uniform(0.1, 0.25)) * math.sqrt(kc * jred)
            truth["stiffness"], truth["damping"] = kc, p["dc"]
            h = 2e-6
        else:
            raise ValueError(effect)
    return truth, delay, h


def hidden_set(effect: str | None, seed: int, rate: float = 200.0, also: str | None = None):
    """(SimSet, true effect parameters, true load (J, b, Tc) column side) for ``effect`` (None: clean);
    ``also`` hides a second effect (its parameters join the first's)."""
    rng = np.random.default_rng(seed)
    m = motor().motor
    N = 5.0
    J_L = 0.05 * rng.uniform(0.8, 1.25)
    b_L = 0.05 * rng.uniform(0.8, 1.25)
    Tc_L = 0.4 * rng.uniform(0.85, 1.15)
    kw = dict(
        Jm=m.Jm,
        bm=m.b,
        Tcm=m.Tcf,
        Jl=J_L / N**2,
        bl=b_L / N**2,
        Tcl_pos=Tc_L / N,
        Tcl_neg=Tc_L / N,
        kt=m.kt,
        kg=m.kg,
        R=m.R,
    )
    truth, delay, h = hide([e for e in (effect, also) if e], rng, kw, HIDDEN_RANGES)
    exps = open_loop_logs(kw, delay, h, rng, rate)
    rig = {"gear_ratio": N, "encoder_counts_per_rev": CPR, "voltage_limit_V": 24.0, "motor_resistance_ohm": m.R}
    return SimSet(f"hidden-{seed}", rig, tuple(exps)), truth, (J_L, b_L, Tc_L)


def open_loop_logs(
    kw: dict, delay: float, h: float, rng, rate: float = 200.0, gap: float | None = None, clock: Clock | None = None
) -> list[SimExperiment]:
    """The SEQUENCES as open-loop-step logs of the reference plant ``kw`` (ref_params names), each from a
    random place in the travel; with ``gap``, each also from a random place in the slack; with ``clock``, each at
    its session time (a drifting friction's)."""
    exps = []
    for eid, seq in SEQUENCES.items():
        starts = np.concatenate([[0.0], np.cumsum([d for _, d in seq])])
        t = np.arange(int(round(starts[-1] * rate)) + 1) / rate
        k = np.searchsorted(t, starts[:-1] - 1e-12)
        breaks = t[np.minimum(k, len(t) - 1)]
        vals = np.array([float(v) for v, _ in seq])
        slack = {} if gap is None else {"slack0": float(rng.uniform(-0.5, 0.5)) * gap}
        theta0 = float(rng.uniform(-30, 30))
        at = {} if clock is None else {"t0": clock.start(eid, float(t[-1]))}
        th = ref_simulate(t, breaks, vals, ref_params(**kw, **slack, **at, **tones(kw, eid)), delay, h, theta0)
        logged = vals[np.searchsorted(breaks, t, side="right") - 1] + rng.normal(0, 0.02, t.shape)
        counts = np.floor(th * CPR / (2 * math.pi)).astype(np.int64)
        exps.append(
            SimExperiment(
                eid,
                "open-loop-step",
                f"loaded/{eid}.csv",
                {"time_s": t, "voltage_V": logged, "position_counts": counts},
            )
        )
    return exps
