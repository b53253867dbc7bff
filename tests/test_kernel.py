"""The exact kernel against closed forms and an independent fine-step reference (tests/support/reference.py)."""

import math

import numpy as np
import pytest

from steerid.core.shots import cut, pack
from steerid.models.ext_kernel import simulate_ext, simulate_ext_packed
from steerid.models.layout import X_GAP, X_H, X_MODE, ext_array
from steerid.models.kernel import kernel_params, simulate_zoh
from support.reference import reference_piecewise, reference_zoh

# a G-CART-like loaded shaft and a bare motor, both voltage driven (a = kt/R, c = kt kg/R)
KT = KG = 0.06
R = 2.0
CASES = {
    "bare motor": dict(J=6e-5, b=2e-4, Tc=0.02),
    "loaded": dict(J=2.06e-3, b=2.2e-3, Tc=0.1),
    "heavy friction": dict(J=1e-3, b=1e-4, Tc=0.25),
}


def params(case, ilim=math.inf):
    c = CASES[case]
    return kernel_params(c["J"], c["b"], c["Tc"], KT / R, KT * KG / R, KT * ilim)


@pytest.mark.slow
def test_linear_regime_closed_form():
    """Steady speed (kt V/R - Tc)/(b + kt kg/R) and exponential approach with tau = J/(b + kt kg/R)."""
    for case in CASES:
        c = CASES[case]
        beta = c["b"] + KT * KG / R
        tau = c["J"] / beta
        t = np.linspace(0, 8 * tau, 2001)
        V = 12.0
        th, w = simulate_zoh(t, np.full_like(t, V), 0.0, 0.0, params(case))
        wss = (KT * V / R - c["Tc"]) / beta
        assert np.max(np.abs(w - wss * (1 - np.exp(-t / tau)))) < 1e-9 * wss
        assert np.max(np.abs(th - wss * (t - tau * (1 - np.exp(-t / tau))))) < 1e-9 * wss * t[-1]


@pytest.mark.parametrize("delay", [0.0, 3.1e-4])
@pytest.mark.scorecard
def test_a_jittered_clock_keeps_the_closed_form(delay):
    """A logger's clock jitters (EMPS: 1 ms +- 30 ns), so no two intervals are equal: the kernel then steps its
    cached coefficients by the exact identities for the tiny difference (kernel._cached), and with a dead time
    every sample splits into two intervals that alternate (two cache slots). Per interval, written out with
    math.exp alone: w1 = w0 e + A/B (1 - e), theta1 = theta0 + w0 (1 - e)/B + A/B (h - (1 - e)/B), moving
    forward all the way (Coulomb constant)."""
    rng = np.random.default_rng(7)
    t = np.arange(0, 2.0, 1e-3)
    t[1:] += rng.normal(0, 3e-8, t.size - 1)
    u = 8.0 + 2.0 * np.sin(7.0 * t) + rng.normal(0, 0.5, t.size)  # a new input every sample
    J, b, Tc = 2e-3, 4e-3, 1e-2
    p = kernel_params(J, b, Tc, 0.05, 0.0)  # effort-like: torque a u
    E = ext_array(JL=J, BL=b, TCP=Tc, TCN=Tc, A=0.05, C=0.0)
    th, w = simulate_ext(t + delay, u, t.copy(), 0.0, 0.3, E, 0.0)
    if delay == 0.0:
        th_z, w_z = simulate_zoh(t, u, 0.0, 0.3, p)
        assert np.max(np.abs(th - th_z)) <= 1e-13 * np.ptp(th) and np.max(np.abs(w - w_z)) <= 1e-13 * np.ptp(w)
    # the reference: breakpoints of the delayed input merged with the output times
    edges = np.union1d(t, (t + delay)[(t + delay) < t[-1]])
    B = b / J
    x, v, ref_th, ref_w = 0.0, 0.3, [0.0], [0.3]
    for a_, b_ in zip(edges[:-1], edges[1:]):
        j = max(np.searchsorted(t + delay, a_, side="right") - 1, 0)
        A = (0.05 * u[j] - Tc) / J
        h = b_ - a_
        e = math.exp(-B * h)
        x += v * (1 - e) / B + A / B * (h - (1 - e) / B)
        v = v * e + A / B * (1 - e)
        if np.any(t == b_):
            ref_th.append(x)
            ref_w.append(v)
    assert min(ref_w) > 0  # the regime never changed
    assert np.max(np.abs(th - np.array(ref_th))) <= 1e-9 * np.ptp(th)
    assert np.max(np.abs(w - np.array(ref_w))) <= 1e-9 * np.ptp(w)


def test_stuck_below_friction_exactly():
    for case in CASES:
        c = CASES[case]
        v_break = c["Tc"] * R / KT
        t = np.linspace(0, 1, 201)
        th, w = simulate_zoh(t, np.full_like(t, 0.999 * v_break), 0.1, 0.0, params(case))
        assert np.all(w == 0.0) and np.all(th == 0.1)
        th, w = simulate_zoh(t, np.full_like(t, 1.01 * v_break), 0.1, 0.0, params(case))
        assert w[-1] > 0


def test_no_chattering_after_stop():
    """A coasting shaft stops and stays at exactly zero speed: no sign flipping around zero."""
    p = params("loaded")
    t = np.linspace(0, 3, 601)
    u = np.where(t < 1.0, 10.0, 0.0)
    th, w = simulate_zoh(t, u, 0.0, 0.0, p)
    stopped = np.flatnonzero(w == 0.0)
    first = stopped[stopped > 200][0]
    assert np.all(w[first:] == 0.0)
    assert np.all(th[first:] == th[first])
    assert np.all(np.diff(th[200 : first + 1]) >= 0)  # never moves backwards


def _random_input(rng, n_seg, vmax):
    levels = rng.choice([-1.0, 1.0], n_seg) * rng.uniform(0.0, vmax, n_seg)
    levels[rng.random(n_seg) < 0.25] = 0.0  # stops
    return levels


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("ilim", [math.inf, 5.0, 2.0])
@pytest.mark.parametrize("seed", [1, 2, 3])
def test_against_fine_step_reference(case, ilim, seed):
    """Random piecewise-constant voltages with reversals and stops; 200 Hz output."""
    rng = np.random.default_rng(seed)
    t = np.arange(0, 4.0, 0.005)
    seg = np.repeat(_random_input(rng, 16, 20.0), len(t) // 16 + 1)[: len(t)]
    c = CASES[case]
    th, w = simulate_zoh(t, seg, 0.0, 0.0, params(case, ilim))
    ref_th, ref_w = reference_zoh(t, seg, c["J"], c["b"], c["Tc"], KT / R, KT * KG / R, KT * ilim)
    travel = np.ptp(ref_th)
    if KT * ilim <= c["Tc"]:  # the limited torque never beats friction: both stay put
        assert travel == 0.0 and np.all(th == 0.0)
        return
    assert travel > 1.0
    err = np.max(np.abs(th - ref_th))
    assert err < 0.005 * travel, f"kernel differs from the reference by {err / travel * 100:.3g} % of travel"
    assert err < 1e-6 * travel  # in fact it is exact to the reference's tolerance
    assert np.all((ref_w == 0) <= (np.abs(w) < 1e-6))


@pytest.mark.slow
def test_effort_drive_matches_reference():
    rng = np.random.default_rng(7)
    t = np.arange(0, 3.0, 0.001)
    force = np.repeat(rng.normal(0, 40.0, 30), 100)[: len(t)]
    th, _ = simulate_zoh(t, force, 0.0, 0.0, kernel_params(95.0, 200.0, 20.0, 1.0, 0.0))
    ref, _ = reference_zoh(t, force, 95.0, 200.0, 20.0, 1.0, 0.0)
    assert np.max(np.abs(th - ref)) < 1e-6 * max(np.ptp(ref), 1e-6)


def _ext(case, ilim=math.inf):
    c = CASES[case]
    return ext_array(JL=c["J"], BL=c["b"], TCP=c["Tc"], TCN=c["Tc"], A=KT / R, C=KT * KG / R, TLIM=KT * ilim)


def test_segments_equal_zoh_and_shift_for_dead_time():
    p = params("loaded", 5.0)
    E = _ext("loaded", 5.0)
    t = np.arange(0, 2.0, 0.005)
    u = np.where((t > 0.3) & (t < 1.2), 18.0, -6.0 * (t >= 1.2))
    th1, _ = simulate_zoh(t, u, 0.0, 0.0, p)
    th2, _ = simulate_ext(t, u, t, 0.0, 0.0, E)
    assert np.allclose(th1, th2, atol=1e-12)
    # a delay of exactly 3 samples equals the input shifted by 3 samples
    th3, _ = simulate_ext(t + 0.015, u, t, 0.0, 0.0, E)
    u_shift = np.concatenate([np.full(3, u[0]), u[:-3]])
    th4, _ = simulate_zoh(t, u_shift, 0.0, 0.0, p)
    assert np.allclose(th3, th4, atol=1e-9)


def test_parameter_checks_name_the_parameter():
    with pytest.raises(ValueError, match="kernel parameter J"):
        kernel_params(0.0, 1.0, 1.0, 1.0, 0.0)
    with pytest.raises(ValueError, match="kernel parameter Tc"):
        kernel_params(1.0, 1.0, -1.0, 1.0, 0.0)


def test_packed_shots_equal_separate_runs():
    """Many shots in one call are the same as each shot on its own, dead time included."""
    rng = np.random.default_rng(11)
    t = np.arange(0, 3.0, 0.005)
    u = np.repeat(_random_input(rng, 12, 20.0), len(t) // 12 + 1)[: len(t)]
    y = np.cumsum(rng.normal(size=len(t)))
    speed = rng.normal(0, 5.0, len(t))
    shots = cut("e", t, y, u, speed, 0.4, 0.0)
    P = pack(shots)
    assert len(shots) == 8 and P.fitted.sum() == len(t) - 1  # windows tile the log once
    p = params("loaded", 5.0)
    E = _ext("loaded", 5.0)
    # the windows after the first continue its speed; only the first one's initial speed is an unknown
    assert P.chain.tolist() == [0] + [1] * 7 and P.free.tolist() == [0]
    for delay in (0.0, 0.012):
        th, om = simulate_ext_packed(
            P.t_out,
            P.o_out,
            P.t_in,
            P.u_in,
            P.o_in,
            P.theta0,
            P.w0,
            E,
            delay,
            np.zeros(len(P.shots)),
            P.chain,
            P.session_s,
        )
        ref_w = None
        for i, s in enumerate(shots):
            a, b = P.o_out[i], P.o_out[i + 1]
            w_start = ref_w[-1] if P.chain[i] else s.w0
            if delay == 0.0:  # against the exact kernel: the input of sample k held to sample k+1
                ref, ref_w = simulate_zoh(s.t, s.u_in[len(s.u_in) - len(s.t) :], s.y[0], w_start, p)
            else:
                ref, ref_w = simulate_ext(s.t_in + delay, s.u_in, s.t, s.y[0], w_start, E)
            assert np.allclose(th[a:b], ref, rtol=0, atol=1e-12) and np.allclose(om[a:b], ref_w, rtol=0, atol=1e-10)


def test_piecewise_reference_agrees_with_the_kernel_and_the_per_sample_reference():
    """tests/support/rigs.py simulates with reference_piecewise; it is checked here against both."""
    c = CASES["loaded"]
    t = np.arange(0, 4.0, 0.005)
    breaks = np.array([0.0, 0.2, 1.2, 1.7, 2.7, 3.2])
    vals = np.array([0.0, 16.0, 0.0, -9.0, 4.0, 0.0])
    u = vals[np.searchsorted(breaks, t, side="right") - 1]
    th = reference_piecewise(t, breaks, vals, c["J"], c["b"], c["Tc"], KT / R, KT * KG / R, KT * 5.0, 0.3)
    k, _ = simulate_zoh(t, u, 0.3, 0.0, params("loaded", 5.0))
    r, _ = reference_zoh(t, u, c["J"], c["b"], c["Tc"], KT / R, KT * KG / R, KT * 5.0, 0.3)
    travel = np.ptp(r)
    assert np.max(np.abs(th - r)) < 1e-6 * travel and np.max(np.abs(th - k)) < 1e-6 * travel


# --- the two-body layouts' exact steps (models/link.py, models/slack.py) ------------------------------


def test_expm_pair_equals_scipy():
    """Phi = expm(A h) and Gam = int_0^h expm(A s) ds (from the block exponential of [[A, I], [0, 0]] h),
    for link matrices from soft to stiff and strongly damped, and for random matrices."""
    from scipy.linalg import expm
    from steerid.models.link import expm_pair, link_matrix

    rng = np.random.default_rng(4)
    mats = []
    for Jm, kc, dc in ((6e-5, 0.8, 1e-3), (1.6e-4, 4689.0, 8.66), (43.0, 1e6, 83.0), (6e-5, 20.0, 0.5)):
        A = np.empty((4, 4))
        link_matrix(Jm, 2e-4, 30 * Jm, 1.5e-3, kc, dc, 0.004, A)
        mats.append(A)
    mats += [rng.normal(0, 10.0 ** rng.uniform(-1, 4), (4, 4)) for _ in range(20)]
    for A in mats:
        for h in (1e-5, 1e-4, 1e-3):
            phi, gam = np.empty((4, 4)), np.empty((4, 4))
            expm_pair(A, h, phi, gam)
            big = np.zeros((8, 8))
            big[:4, :4], big[:4, 4:] = A * h, np.eye(4) * h
            ref = expm(big)
            scale = max(1.0, np.max(np.abs(ref[:4, :4])))
            # (to rounding relative to the largest entry: both are scaled and squared)
            assert np.max(np.abs(phi - ref[:4, :4])) < 1e-9 * scale
            assert np.max(np.abs(gam - ref[:4, 4:])) < 1e-9 * max(h, np.max(np.abs(ref[:4, 4:])))


@pytest.mark.parametrize("kc", [1.5e6, 8e7, 3.2e8])
def test_a_cached_link_step_corrected_for_clock_jitter_equals_a_fresh_one(kc):
    """A logger's clock jitters by 1e-8 s. The compliant link reuses its cached exact step for a sub-step up to
    DT_SLACK / ||A|| longer or shorter and corrects it by a Taylor series: on EMPS's stiff fitted link (||A||
    5e6/s) that correction, not a new matrix exponential, is what a jittered step gets, and it must equal the
    freshly computed step (both moving, no stop): to 1e-10 of the state (three Taylor terms would leave 6e-6
    at EMPS's jitter, the fresh exponential's own squaring rounds at 1e-12)."""
    from steerid.models.layout import DT_SLACK, N_S, S_KEY
    from steerid.models.link import link_exact

    E = ext_array(JM=14.3, JL=81.0, BL=215.0, TCP=20.3, TCN=20.3, A=1.0)
    from steerid.effects.compliance import EFFECT

    EFFECT.apply(E, {"stiffness": kc, "damping": 1.6e4}, None)
    h0 = 1e-3
    for jitter in (2e-8, -4e-8, 3e-7):
        st = np.zeros(N_S)
        st[S_KEY + 3] = math.inf
        st[:4] = (0.1, 0.05, 0.1 - 2e-7, 0.05)
        warm = st.copy()
        assert link_exact(warm, 120.0, 0.0, h0, E)  # the cache now holds the step h0
        cached, fresh = warm.copy(), warm.copy()
        fresh[S_KEY + 3] = math.inf
        assert link_exact(cached, 120.0, 0.0, h0 + jitter, E) and link_exact(fresh, 120.0, 0.0, h0 + jitter, E)
        reused = abs(jitter) * warm[S_KEY + 3] <= DT_SLACK
        assert reused == (cached[S_KEY] == h0)  # reused where it is within DT_SLACK
        scale = np.abs(fresh[:4]) + np.abs(fresh[:4] - warm[:4])
        assert np.all(np.abs(cached[:4] - fresh[:4]) <= 1e-10 * scale + 1e-18), (kc, jitter)
    if kc <= 8e7:
        assert abs(2e-8) * warm[S_KEY + 3] <= DT_SLACK  # EMPS's link and jitter: a reuse


def _jittered(t_end, rate, seed):
    t = np.arange(0, t_end, 1.0 / rate)
    t[1:] += np.random.default_rng(seed).normal(0, 2e-5 / rate, t.size - 1)  # a logger's clock
    return t


TWO_BODY = {
    # the effort logs' fitted link (8.7 N m s/rad: the explicit step needed 10 us), load sticking in pauses
    "compliance, stiff and overdamped": dict(bodies=1, kc=4689.0, dc=8.66),
    "compliance, soft and light": dict(bodies=1, kc=0.6, dc=2e-4),
    "backlash, wide": dict(bodies=2, gap=0.6),
    "backlash, narrow": dict(bodies=2, gap=0.02),
}


@pytest.mark.parametrize("case", sorted(TWO_BODY))
def test_exact_two_body_steps_against_the_reference(case):
    """An effort-driven two-body rig (friction per direction on the steering, the motor frictionless as
    on an effort rig) with torque steps, pauses and reversals on a jittered 1 kHz clock: the kernel's
    exact steps against the independent reference at 1 us Euler steps."""
    from support.reference_effects import ref_params, ref_simulate

    kw = TWO_BODY[case]
    Jm, Jl = 1.6e-4, 1.84e-3
    p = ref_params(Jm=Jm, Jl=Jl, bl=1.5e-3, Tcl_pos=0.03, Tcl_neg=0.003, effort=1.0, **kw)
    t = _jittered(3.0, 1000.0, 3)
    breaks = np.array([0.0, 0.1, 0.7, 1.0, 1.6, 1.9, 2.5])
    vals = np.array([0.0, 0.12, 0.0, -0.09, 0.05, 0.0, -0.15])
    ref = ref_simulate(t, breaks, vals, p, 0.0, 1e-6, 0.0)
    E = ext_array(JM=Jm, JL=Jl, BL=1.5e-3, TCP=0.03, TCN=0.003, A=1.0, H=1e-3 if kw["bodies"] == 1 else 2.5e-4)
    if kw["bodies"] == 1:
        from steerid.effects.compliance import EFFECT

        EFFECT.apply(E, {"stiffness": kw["kc"], "damping": kw["dc"]}, None)
    else:
        E[X_MODE], E[X_GAP] = 2.0, kw["gap"]
    th, _ = simulate_ext(breaks, vals, t, 0.0, 0.0, E)
    travel = np.ptp(ref)
    err = np.max(np.abs(th - ref))
    assert err < 2e-3 * travel, f"{case}: {err / travel * 100:.3f} % of travel"


ANGLE = {
    # a pendulum on a 5:1 gear (zero angle off centre) and a motor's detents (6 per revolution), alone and
    # behind a compliant chain
    "gravity, rigid": (
        dict(grav=0.05, gn=0.2, gz=0.4),
        dict(),
        {"gravity": {"gravity_torque": 0.05, "zero_angle": 0.4}},
    ),
    "cogging, rigid": (
        dict(cog=0.02, ncog=6.0),
        dict(),
        {"cogging": {"cogging_torque": 0.02, "cogging_period": 2 * math.pi / 6, "cogging_phase": 0.0}},
    ),
    "gravity and cogging, compliant": (
        dict(grav=0.04, gn=0.2, gz=-0.3, cog=0.015, ncog=6.0, bodies=1, kc=40.0, dc=0.05),
        dict(stiffness=40.0, damping=0.05),
        {
            "gravity": {"gravity_torque": 0.04, "zero_angle": -0.3},
            "cogging": {"cogging_torque": 0.015, "cogging_period": 2 * math.pi / 6, "cogging_phase": 0.0},
        },
    ),
}


@pytest.mark.parametrize("case", sorted(ANGLE))
def test_angle_torques_against_the_reference(case):
    """gravity (-G sin(theta/N - z) on the steering) and cogging (-C sin(2 pi theta/P + phase) on the motor), as
    the effects write them into the kernel, against the independent reference (1 us Euler) on an effort rig with
    torque steps, stops and reversals on a jittered clock."""
    from support.reference_effects import ref_params, ref_simulate
    from steerid import effects

    ref_kw, link, effs = ANGLE[case]
    Jm, Jl = 1.6e-4, 1.84e-3
    p = ref_params(Jm=Jm, Jl=Jl, bl=1.5e-3, Tcl_pos=0.03, Tcl_neg=0.02, effort=1.0, **ref_kw)
    t = _jittered(3.0, 1000.0, 5)
    breaks = np.array([0.0, 0.1, 0.7, 1.0, 1.6, 1.9, 2.5])
    vals = np.array([0.0, 0.12, 0.0, -0.09, 0.05, 0.0, -0.15])
    ref = ref_simulate(t, breaks, vals, p, 0.0, 1e-6, 0.0)
    ctx = effects.Context(
        effort=True,
        linear=False,
        R=None,
        kt=None,
        Jm=Jm,
        Tcm=0.0,
        J=Jm + Jl,
        b=1.5e-3,
        Tc=0.03,
        u_max=0.15,
        w_max=60.0,
        gear_ratio=5.0,
    )
    E = ext_array(JM=Jm if link else 0.0, JL=Jl if link else Jm + Jl, BL=1.5e-3, TCP=0.03, TCN=0.02, A=1.0, H=1e-3)
    if link:
        effects.get("compliance").apply(E, link, ctx)
    for name, params in effs.items():
        effects.get(name).apply(E, params, ctx)
        E[X_H] = min(E[X_H], effects.get(name).step_s)
    th, _ = simulate_ext(breaks, vals, t, 0.0, 0.0, E)
    travel = np.ptp(ref)
    err = np.max(np.abs(th - ref))
    assert err < 3e-3 * travel, f"{case}: {err / travel * 100:.3f} % of travel"
    # and the effects change the motion (the test would pass on a kernel that ignored them otherwise)
    plain = ref_simulate(
        t,
        breaks,
        vals,
        ref_params(
            Jm=Jm,
            Jl=Jl,
            bl=1.5e-3,
            Tcl_pos=0.03,
            Tcl_neg=0.02,
            effort=1.0,
            **{k: v for k, v in ref_kw.items() if k in ("bodies", "kc", "dc")},
        ),
        0.0,
        1e-6,
        0.0,
    )
    assert np.max(np.abs(plain - ref)) > 30 * err


@pytest.mark.scorecard
def test_the_commands_call_each_kernel_with_the_one_signature_make_install_compiles():
    """numba compiles a kernel anew for every argument type (a read-only array is another): after
    steerid.models.warm, fit-load, diagnose and tune-pid on the example add no signature, so the first run
    after install pays no compilation (it paid 6 s)."""
    import subprocess
    import sys

    code = (
        "import steerid\n"
        "from steerid.models import warm, ext_kernel, closed_loop, kernel\n"
        "warm.warm()\n"
        "fs = (ext_kernel.simulate_ext, ext_kernel.simulate_ext_packed, closed_loop.closed_loop, kernel.simulate_zoh)\n"
        "before = [len(f.signatures) for f in fs]\n"
        "steerid.fit_load('recordings/example', motor='configs/example-model.yaml')\n"
        "steerid.diagnose('recordings/example', 'configs/example-model.yaml')\n"
        "steerid.tune_pid('configs/example-model.yaml', baseline='recordings/example')\n"
        "print(*before)\nprint(*[len(f.signatures) for f in fs])\n"
    )
    from support import ROOT

    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 0, p.stderr
    before, after = p.stdout.split("\n")[-3:-1]
    assert before == after == "1 1 1 1", p.stdout
