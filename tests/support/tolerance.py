"""Comparisons that hold on any CPU: fitted documents and regenerated recording sets.

A float computed on another processor (another BLAS kernel, FMA or not in the JIT's code, another
thread count) differs in its last bits, and an optimiser started from such a point may end a little
elsewhere. So stored outputs are compared per key, never at fixed digits:

- a figure ``{value, std}``: within STD_SHARE of its own standard error, or REL of its value;
- any other float: within REL (relative) or ABS;
- a float whose sibling key holds its standard error (``tau_s`` beside ``tau_std_s``): as a figure;
- an uncertainty itself (``std``, ``spread``, ``*_std_*``): within UNC_REL, as an estimate of a
  spread is itself uncertain;
- a ``parameters`` mapping beside ``fitted`` figures: each fitted one as that figure;
- the std of a figure whose std is at least its value (not determined): not compared;
- a candidate's ``std`` mapping beside its ``parameters``: each within UNC_REL, except for a parameter
  the data do not determine (std at least its value on either side, or a value at zero), whose std's
  size means nothing;
- a residual figure (``rms_*``, ``heldout_rms_*``, ``*_residual``): within RMS_REL, as the rms of a residual near the
  noise floor moves by percents when the model's parameters move by a hundredth of their std (the
  parameters themselves are held to STD_SHARE);
- a float of KEY_ABS (a delay far below the sample interval): within that absolute tolerance;
- an integer: exactly, except evaluation counts (``nfev``, ``iterations`` ...), which an optimiser's
  path changes;
- a candidate that both documents mark ``negligible`` (its fit left the effect switched off: an inductance
  of 1e-8 H, a spring of 1e-10 N m/rad): its ``parameters`` and ``std`` are not compared, as a flat cost
  leaves them anywhere near zero (the example's inductance candidate: 1.4e-8 H on one machine, 2.5e-9 on
  another, each with a std of 1e-17);
- a string: its text exactly, the numbers printed in it within REL or one unit of their last digit; the
  new text may go on after the stored one (a verdict that now says more).

A tuning (pid.yaml) is the optimum of a flat index under constraints that bind: another CPU's
rounding of the model moves the gains by percents and the step metrics that follow from them by
more. :func:`tuning_differences` holds the gains to GAIN_REL, the rate exactly, the same keys, and
the margins of both to the constraints pid.yaml states.

Regenerated recording sets: the same files, manifests equal, every CSV with the same header and rows;
an encoder column (``*_counts``) may differ by one count in a few rows (a one-ulp difference flips a
rounding), other columns within SET_REL of the column's scale.
"""

from __future__ import annotations

import math
import re
from pathlib import Path


STD_SHARE = 0.25  # of a figure's own standard error
REL = 2e-3  # of a plain float (stated relative tolerance)
ABS = 1e-12
UNC_REL = 0.05  # of a standard error or spread
RMS_REL = 0.10  # of a residual's rms
KEY_ABS = {"delay_s": 1e-6}  # s: a fitted delay of a step, 0.02 % of the 5 ms sample it is resolved within
EVALUATIONS = {"nfev", "njev", "nit", "iterations", "evaluations", "restarts", "seconds", "elapsed_s"}
IGNORE = {"source", "manifest"}  # paths of the machine that wrote them
_NUM = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def _printed_unit(text: str) -> float:
    """One unit of the last digit ``text`` prints (``4.99667`` -> 1e-5, ``1.2e-3`` -> 1e-4)."""
    mant, _, exp = text.lower().partition("e")
    decimals = len(mant.split(".")[1]) if "." in mant else 0
    return 10.0 ** (-decimals + (int(exp) if exp else 0))


def _close(a: float, b: float, tol: float) -> bool:
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    if math.isinf(a) or math.isinf(b):
        return a == b
    return abs(a - b) <= tol


def _strings(a: str, b: str, path: str) -> list[str]:
    if a == b:
        return []
    if _NUM.sub("#", a) != _NUM.sub("#", b) and not _NUM.sub("#", a).startswith(_NUM.sub("#", b)):
        return [f"{path}: {a!r} vs {b!r}"]  # (a new text may go on after the stored one: it says more)
    for x, y in zip(_NUM.findall(a), _NUM.findall(b)):
        fx, fy = float(x), float(y)
        tol = max(REL * max(abs(fx), abs(fy)), 1.01 * max(_printed_unit(x), _printed_unit(y)))
        if not _close(fx, fy, tol):
            return [f"{path}: {a!r} vs {b!r} ({x} vs {y})"]
    return []


def _stds(a: dict, b: dict, va: dict, vb: dict, path: str) -> list[str]:
    out = []
    for k in sorted(set(a) | set(b)):
        x, y = a.get(k), b.get(k)
        if not (isinstance(x, (int, float)) and isinstance(y, (int, float))):
            out += differences(x, y, f"{path}.{k}")
            continue
        value = min(abs(float(va.get(k, 0.0) or 0.0)), abs(float(vb.get(k, 0.0) or 0.0)))
        if value < ABS or max(abs(x), abs(y)) >= value:
            continue  # not determined by the data: its std's size means nothing
        if not _close(float(x), float(y), UNC_REL * max(abs(x), abs(y))):
            out.append(f"{path}.{k}: {x} vs {y}")
    return out


def _undetermined(a: dict, b: dict) -> bool:
    """A figure ``{value, std}`` whose std is at least its value on either side."""
    try:
        return any(abs(float(x["std"])) >= abs(float(x["value"])) for x in (a, b))
    except (KeyError, TypeError, ValueError):
        return False


def _against(a: dict, b: dict, fa: dict, fb: dict, path: str) -> list[str]:
    """A ``parameters`` mapping whose fitted entries are figures beside it (``fitted``): each such value
    within STD_SHARE of that figure's std; the others as any value."""
    out = []
    for k in sorted(set(b)):
        if k not in a:
            out.append(f"{path}.{k}: missing from the new output")
        elif isinstance(fa.get(k), dict) and isinstance(fb.get(k), dict) and "std" in fa[k] and "std" in fb[k]:
            sd = max(abs(float(fa[k]["std"])), abs(float(fb[k]["std"])))
            tol = max(STD_SHARE * sd, REL * max(abs(a[k]), abs(b[k])), ABS)
            if not _close(float(a[k]), float(b[k]), tol):
                out.append(f"{path}.{k}: {a[k]} vs {b[k]} (std {sd:.3g})")
        else:
            out += differences(a[k], b[k], f"{path}.{k}")
    return out


def _std_of(a: dict, b: dict, k: str) -> float | None:
    """The standard error of key ``k`` of the mappings (``value`` -> ``std``, ``tau_s`` -> ``tau_std_s``),
    the larger of the two sides; None when there is none."""
    names = ["std"] if k == "value" else [s for s in a if "std_" in s and s.replace("std_", "", 1) == k]
    for n in names:
        x, y = a.get(n), b.get(n)
        if isinstance(x, (int, float)) and isinstance(y, (int, float)) and not isinstance(x, bool):
            return float(max(abs(x), abs(y)))
    return None


def differences(a, b, path: str = "") -> list[str]:
    """Where the new document ``a`` differs from the stored ``b`` beyond what another CPU explains (empty:
    the same). A key only ``a`` has is accepted: docs/cli.md's keys are added to, never dropped."""
    out: list[str] = []
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b), key=str):
            if k in IGNORE:
                continue
            if k not in b:
                continue  # a key the stored output predates (keys are only ever added)
            if k not in a:
                out.append(f"{path}.{k}: missing from the new output")
            elif k in ("parameters", "std") and a.get("negligible") is True and b.get("negligible") is True:
                continue  # a candidate whose fit left its effect off: numbers a flat cost left
            elif (
                k == "std"
                and isinstance(a[k], dict)
                and isinstance(b[k], dict)
                and isinstance(a.get("parameters"), dict)
            ):
                out += _stds(a[k], b[k], a["parameters"], b.get("parameters") or {}, f"{path}.std")
            elif k == "parameters" and isinstance(a[k], dict) and isinstance(a.get("fitted"), dict):
                out += _against(a[k], b[k], a["fitted"], b.get("fitted") or {}, f"{path}.parameters")
            elif k == "std" and _undetermined(a, b):
                continue  # a std at least its value: its size means nothing
            elif isinstance(a[k], float) and isinstance(b[k], float) and _std_of(a, b, k) is not None:
                sd = _std_of(a, b, k)
                tol = max(STD_SHARE * sd, REL * max(abs(a[k]), abs(b[k])), ABS)
                if not _close(a[k], b[k], tol):
                    out.append(f"{path}.{k}: {a[k]} vs {b[k]} (std {sd:.3g})")
            else:
                out += differences(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{path}: {len(a)} vs {len(b)} entries"]
        for i, (x, y) in enumerate(zip(a, b)):
            out += differences(x, y, f"{path}[{i}]")
    elif isinstance(a, bool) or isinstance(b, bool):
        if a != b:
            out.append(f"{path}: {a!r} vs {b!r}")
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)):
        key = path.rsplit(".", 1)[-1]
        if isinstance(a, int) and isinstance(b, int) and key not in EVALUATIONS:
            if a != b:
                out.append(f"{path}: {a} vs {b}")
        elif key not in EVALUATIONS:
            rel = (
                UNC_REL
                if (key in ("std", "spread") or key.startswith("std") or "_std" in key)
                else RMS_REL
                if ("rms_" in key or key.startswith("rms") or key.endswith("residual"))
                else REL
            )
            tol = max(rel * max(abs(a), abs(b)), KEY_ABS.get(key, ABS))
            if not _close(float(a), float(b), tol):
                out.append(f"{path}: {a} vs {b}")
    elif isinstance(a, str) and isinstance(b, str):
        out += _strings(a, b, path)
    elif a != b:
        out.append(f"{path}: {a!r} vs {b!r}")
    return out


def set_differences(a: Path, b: Path) -> list[str]:
    """Where recording sets ``a`` and ``b`` differ beyond a one-ulp difference of another CPU: the set
    comparison steerid's demo uses too (steerid.io.setdiff), with this module's document rule for YAML."""
    from steerid.io.setdiff import set_differences as sets

    return sets(a, b, documents=differences)


GAIN_REL = 0.10


def _paths(doc, path=""):
    if isinstance(doc, dict):
        out = {path}
        for k, v in doc.items():
            out |= _paths(v, f"{path}.{k}")
        return out
    if isinstance(doc, list):
        return {path} | {p for x in doc for p in _paths(x, f"{path}[]")}
    return {path}


def tuning_differences(a: dict, b: dict) -> list[str]:
    """Where two pid.yaml documents differ beyond another CPU's rounding (see the module's note)."""
    out = []
    if not _paths(b) <= _paths(a):
        out.append(f"keys missing from the new output: {sorted(_paths(b) - _paths(a))[:6]}")
    for k in ("kp", "ki", "kd"):
        x, y = a["pid"][k], b["pid"][k]
        if not _close(x, y, GAIN_REL * max(abs(x), abs(y))):
            out.append(f".pid.{k}: {x} vs {y}")
    if a["pid"]["rate_hz"] != b["pid"]["rate_hz"]:
        out.append(f".pid.rate_hz: {a['pid']['rate_hz']} vs {b['pid']['rate_hz']}")
    for name, doc in (("a", a), ("b", b)):
        m, c = doc["margins"], doc.get("constraints", {})
        gm, pm, ms = c.get("gain_margin_dB", 6.0), c.get("phase_margin_deg", 45.0), c.get("peak_sensitivity", 2.0)
        gm, pm, ms = (x.get("min", x.get("max")) if isinstance(x, dict) else x for x in (gm, pm, ms))
        if not (
            m["gain_margin_dB"] >= gm - 0.05
            and m["phase_margin_deg"] >= pm - 0.05
            and m["peak_sensitivity"] <= ms + 0.01
        ):
            out.append(f"{name}: margins {m} miss the constraints")
    return out
