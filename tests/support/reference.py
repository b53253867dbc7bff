"""An independent fine-step reference of the base model: scipy solve_ivp with stick/slip events.

It shares no code with steerid's kernel: the torque limit is a clip in the right-hand side,
motion ends at a zero-speed event, and a stuck shaft restarts only when the driving torque
exceeds the Coulomb friction.
"""

import math

import numpy as np
from scipy.integrate import solve_ivp


def reference_zoh(t, u, J, b, Tc, a, c, Tlim=math.inf, theta0=0.0, rtol=1e-11, max_step=None):
    th, w = theta0, 0.0
    out_th, out_w = [th], [w]
    for k in range(len(t) - 1):
        t0, t1, uk = t[k], t[k + 1], u[k]
        while t0 < t1:
            T0 = float(np.clip(a * uk, -Tlim, Tlim))
            if w == 0.0:
                if abs(T0) <= Tc:
                    break  # stuck for the rest of the interval
                s = math.copysign(1.0, T0)
            else:
                s = math.copysign(1.0, w)

            def rhs(_, y, s=s):
                T = min(max(a * uk - c * y[1], -Tlim), Tlim)
                return [y[1], (T - b * y[1] - s * Tc) / J]

            def stop(_, y, s=s):
                return y[1] * s - (1e-300 if w == 0.0 else 0.0)

            stop.terminal = True
            stop.direction = -1
            sol = solve_ivp(
                rhs,
                (t0, t1),
                [th, w],
                method="DOP853",
                rtol=rtol,
                atol=1e-13,
                events=stop,
                max_step=max_step or (t1 - t0) / 4,
            )
            th, w = float(sol.y[0, -1]), float(sol.y[1, -1])
            if sol.status == 1:  # reached zero speed
                th, w = float(sol.y_events[0][0][0]), 0.0
                t0 = float(sol.t_events[0][0])
                if t1 - t0 < 1e-14:
                    break
            else:
                t0 = t1
        out_th.append(th)
        out_w.append(w)
    return np.array(out_th), np.array(out_w)


def reference_piecewise(t_out, breaks, values, J, b, Tc, a, c, Tlim=math.inf, theta0=0.0, rtol=1e-10):
    """Positions at ``t_out`` for an input ``values[j]`` held from ``breaks[j]`` (fine-step, dense output).

    One solve_ivp run per constant-input stretch between stops, so long experiments with few
    steps are cheap; ``values[0]`` also applies before ``breaks[0]``.
    """
    t_out = np.asarray(t_out, float)
    out = np.empty_like(t_out)
    th, w = theta0, 0.0
    edges = list(np.asarray(breaks, float)[1:]) + [t_out[-1] + 1.0]
    k = 0  # next output sample to fill
    t0 = float(t_out[0])
    for j, t1 in enumerate(edges):
        uk = float(values[j])
        t1 = max(float(t1), t0)
        while t0 < t1:
            T0 = float(np.clip(a * uk, -Tlim, Tlim))
            if w == 0.0:
                if abs(T0) <= Tc:  # stuck until the input changes
                    while k < len(t_out) and t_out[k] < t1:
                        out[k] = th
                        k += 1
                    t0 = t1
                    break
                s = math.copysign(1.0, T0)
            else:
                s = math.copysign(1.0, w)

            def rhs(_, y, s=s, uk=uk):
                T = min(max(a * uk - c * y[1], -Tlim), Tlim)
                return [y[1], (T - b * y[1] - s * Tc) / J]

            def stop(_, y, s=s, w_start=w):
                return y[1] * s - (1e-300 if w_start == 0.0 else 0.0)

            stop.terminal = True
            stop.direction = -1
            sol = solve_ivp(
                rhs,
                (t0, t1),
                [th, w],
                method="DOP853",
                rtol=rtol,
                atol=1e-13,
                events=stop,
                dense_output=True,
                max_step=(t1 - t0) / 8,
            )
            t_end = float(sol.t_events[0][0]) if sol.status == 1 else t1
            while k < len(t_out) and t_out[k] < t_end:
                out[k] = sol.sol(t_out[k])[0]
                k += 1
            if sol.status == 1:
                th, w = float(sol.y_events[0][0][0]), 0.0
            else:
                th, w = float(sol.y[0, -1]), float(sol.y[1, -1])
            t0 = t_end
    while k < len(t_out):
        out[k] = th
        k += 1
    return out
