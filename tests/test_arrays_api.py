"""Arrays in, arrays out: steerid.simulate(model, t, u) against closed forms and python-control, and
steerid.to_control() against python-control's own margins of it."""

import math
from dataclasses import replace

import numpy as np
import pytest

import steerid
from support import CONFIGS
from steerid.errors import InputError
from steerid.models.params import Extension, LoadParams, Model
from steerid.tune.linear import analyse, linear_plant

control = pytest.importorskip("control")


def _linear_example() -> Model:
    """The example's model without what a linear system cannot hold: Coulomb friction and the current limit."""
    m = steerid.load_model(CONFIGS / "example-model.yaml")
    return replace(m, motor=replace(m.motor, Tcf=0.0), load=replace(m.load, Tc=0.0), extensions=())


def test_an_effort_step_is_the_closed_form():
    """J w' = T - b w from rest: w = T/b (1 - e^(-t b/J)), theta = T/b (t - J/b (1 - e^(-t b/J)))."""
    J, b, T = 0.02, 0.05, 0.3
    m = Model(motor=None, load=LoadParams(J=J, b=b, Tc=0.0))
    t = np.linspace(0.0, 3.0, 601)
    df = steerid.simulate(m, t, np.full_like(t, T))
    assert list(df.columns) == ["time_s", "torque_N_m", "position_rad", "speed_rad_per_s", "steering_angle_rad"]
    e = np.exp(-t * b / J)
    np.testing.assert_allclose(df["speed_rad_per_s"], T / b * (1 - e), rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(df["position_rad"], T / b * (t - J / b * (1 - e)), rtol=1e-6, atol=1e-9)


def test_a_voltage_sequence_is_python_controls_zoh_response():
    """Held voltages on the frictionless example: python-control's exact sampled response (c2d, zoh) of the
    StateSpace to_control gives."""
    m = _linear_example()
    dt = 0.005
    t = np.arange(0.0, 2.0, dt)
    u = np.select([t < 0.4, t < 1.1, t < 1.5], [6.0, -3.0, 10.0], 0.0)
    df = steerid.simulate(m, t, u, theta0=0.3, w0=-2.0)
    Pd = control.c2d(steerid.to_control(m), dt, "zoh")
    ref = control.forced_response(Pd, t, u, X0=[0.3, -2.0], return_x=True)
    np.testing.assert_allclose(df["position_rad"], ref.outputs, rtol=1e-6, atol=1e-8)
    np.testing.assert_allclose(df["speed_rad_per_s"], ref.states[1], rtol=1e-6, atol=1e-7)
    np.testing.assert_allclose(df["steering_angle_rad"], df["position_rad"] / m.gear_ratio)


@pytest.mark.parametrize("gains,tf", [((20.0, 5.0, 0.5), 0.01), ((8.0, 0.0, 0.0), 0.0), ((40.0, 60.0, 1.5), 0.02)])
def test_margins_are_python_controls(gains, tf):
    """The discrete PID (docs/tune.md) around c2d(to_control()): python-control's stability_margins are
    steerid's gain and phase margins, crossover and peak sensitivity."""
    m = steerid.load_model(CONFIGS / "example-model.yaml")
    T = 0.005
    ours = analyse(linear_plant(m, T), gains, tf)
    kp, ki, kd = gains
    al = tf / (tf + T) if tf > 0 else 0.0
    z = control.tf([1, 0], [1], T)
    C = kp + ki * T * z / (z - 1) + kd * (1 - al) * (z - 1) / (T * (z - al))
    L = C * control.c2d(steerid.to_control(m), T, "zoh")
    gm, pm, sm, _, wgc, _ = control.stability_margins(L)
    assert ours.phase_margin_deg == pytest.approx(pm, abs=0.2)
    assert ours.crossover_rad_per_s == pytest.approx(wgc, rel=0.01)
    assert ours.gain_margin_dB == pytest.approx(20 * math.log10(gm), abs=0.1)
    assert ours.peak_sensitivity == pytest.approx(1.0 / sm, rel=0.01)
    assert ours.stable == bool(np.all(np.abs(control.poles(control.feedback(L, 1))) < 1))


def test_a_dead_time_is_its_pade_approximant():
    m = steerid.load_model(CONFIGS / "example-model.yaml")
    tau = 0.012
    md = replace(m, extensions=m.extensions + (Extension("dead-time", {"delay": tau}),))
    P0, Pd = steerid.to_control(m), steerid.to_control(md, pade_order=4)
    assert Pd.nstates == P0.nstates + 4
    w = np.logspace(-1, math.log10(0.5 / tau), 40)
    exact = control.frequency_response(P0, w).complex.ravel() * np.exp(-1j * w * tau)
    approx = control.frequency_response(Pd, w).complex.ravel()
    np.testing.assert_allclose(np.abs(approx), np.abs(exact), rtol=1e-3)
    np.testing.assert_allclose(np.angle(approx / exact), 0.0, atol=1e-3)


def test_bad_arrays_name_the_parameter():
    m = _linear_example()
    with pytest.raises(InputError, match="simulate: t: at least two finite times"):
        steerid.simulate(m, [0.0, 0.0, 1.0], [1.0, 1.0, 1.0])
    with pytest.raises(InputError, match=r"simulate: u: one value per time of t \(2 values for 3 times\)"):
        steerid.simulate(m, [0.0, 0.5, 1.0], [1.0, 1.0])
    with pytest.raises(InputError, match="simulate: u: not finite at t = 0.5 s"):
        steerid.simulate(m, [0.0, 0.5, 1.0], [1.0, np.nan, 1.0])
    with pytest.raises(InputError, match="simulate: model: arrays need a model"):
        steerid.simulate(None, [0.0, 1.0], [1.0, 1.0])
