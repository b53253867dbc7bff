"""Read a recording set (format steerid/1) into :class:`~steerid.core.recording.RecordingSet`."""

from __future__ import annotations

import csv
import math
import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import yaml

from ..core.recording import FORMAT, KINDS, Controller, Profile, Recording, RecordingSet, Rig, started_at_s
from ..core.units import explain_bad_column, parse_column, si_factor
from ..errors import InputError, where
from .yamlio import parse

if TYPE_CHECKING:
    import pandas as pd

_RIG_NUMBERS = ("gear_ratio", "encoder_counts_per_rev", "motor_resistance_ohm", "voltage_limit_V", "effort_limit")
# rig facts steerid reads beside the format's own (docs/recordings.md)
RIG_EXTRA = ("current_limit_A", "encoder_max_count_rate_Hz")
TOP_KEYS = ("format", "name", "rig", "experiments")
# keys any experiment may carry: the format's optional ones and steerid's own (an import's provenance, a simulated
# feedback sweep's peak value control)
EXPERIMENT_KEYS = ("file", "kind", "id", "started_at", "notes", "vehicle_speed_kmh", "provenance", "pvc")
# the largest value of a rig fact or key that any rig could have (a value above is a typo or a mutation)
PLAUSIBLE = {
    "gear_ratio": 1e4,
    "encoder_counts_per_rev": 1e9,
    "motor_resistance_ohm": 1e4,
    "voltage_limit_V": 1e5,
    "effort_limit": 1e7,
    "arm_length_m": 100.0,
    "virtual_stiffness_N_per_mm": 1e6,
    "amplitude_N": 1e7,
    "offset_N": 1e7,
    "inertia_mass_kg": 1e5,
    "delay_ms": 1e4,
    "gain": 1e6,
    "rate_hz": 1e6,
    "speed": 1e7,
    "accel": 1e9,
}  # a controller's
SMALLEST = {
    "gear_ratio": 1e-3,
    "encoder_counts_per_rev": 1.0,
    "motor_resistance_ohm": 1e-4,
    "voltage_limit_V": 1e-2,
    "effort_limit": 1e-9,
}
MAX_FILE_BYTES = 2**30  # the largest data file read (1 GiB)
PLAIN_MAX_BYTES = 8 << 20  # plain files up to this size are read by numpy alone (larger: pandas' faster parser)
NUMERIC_FIRST_BYTES = (
    0  # files above this are parsed to numbers first: every file (10x faster than text, bounded memory)
)
MAX_MAGNITUDE = 1e15  # any data value beyond this is not a measurement


def manifest_path(path: str | Path) -> Path:
    """The manifest of SET, given its folder or the manifest itself."""
    p = Path(path)
    if p.is_dir():
        p = p / "manifest.yaml"
    if not p.exists():
        raise InputError(f"{p}: no recording set here (expected a folder with manifest.yaml, or the manifest)")
    return p


def load_yaml(path: Path, what: str = "file") -> Any:
    """Parse a YAML file; syntax errors become an InputError naming the file and line."""
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: cannot read {what}: {exc}") from None
    try:
        return parse(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        at = f" at line {mark.line + 1}" if mark is not None else ""
        raise InputError(f"{path}: not valid YAML{at}: {getattr(exc, 'problem', exc)}") from None


def inside_set(mpath: Path, rel: str, at: str) -> Path:
    """The data file ``rel`` of the manifest at ``mpath``, which must lie inside the set's folder: an
    absolute path, a ``..`` that climbs out, or a symbolic link that leads out is an InputError naming
    the entry (a set others contribute must not make steerid read any file of the machine)."""
    p = Path(rel)
    if p.is_absolute() or p.drive:
        raise InputError(
            f"{at}: {rel!r} is an absolute path; a data file is named relative to the manifest, inside the set's folder"
        )
    root = mpath.parent.resolve()
    full = mpath.parent / p
    real = full.resolve()
    if real != root and root not in real.parents:
        how = "leads out of" if ".." not in p.parts else "climbs out of"
        raise InputError(
            f"{at}: {rel!r} {how} the set's folder {mpath.parent} (to {real}); a data file must lie inside it"
        )
    return full


def read_set(path: str | Path) -> RecordingSet:
    """Read the recording set at ``path`` (folder or manifest.yaml), checking every rule of docs/recordings.md."""
    mpath = manifest_path(path)
    doc = load_yaml(mpath, "manifest")

    def load(exp: dict, rid: str, rig: Rig):
        fpath = inside_set(mpath, exp["file"], where(mpath, experiment=rid, key="file"))
        if fpath.is_dir():
            raise InputError(f"{where(mpath, experiment=rid, key='file')}: {fpath} is a folder, not a data file")
        if not fpath.is_file():
            raise InputError(f"{where(mpath, experiment=rid, key='file')}: file {fpath} does not exist")
        file_at = where(mpath, experiment=rid, file=fpath)
        data, headers = read_csv(fpath, rig, file_at)
        return fpath, file_at, data, headers

    return _parse_set(doc, mpath, load, needs_file=True)


def recording_set(
    frames, rig: dict | None = None, experiments: list | None = None, name: str = "notebook"
) -> RecordingSet:
    """A recording set from pandas DataFrames, checked as :func:`read_set` checks a set on disk.

    Parameters
    ----------
    frames : mapping of str to pandas.DataFrame
        Experiment id -> its data, columns named as in the format (``time_s``, ``voltage_V``,
        ``position_counts``, ...), converted to SI as the reader converts them.
    rig : dict, optional
        The manifest's ``rig`` block (``gear_ratio``, ``encoder_counts_per_rev``, ...).
    experiments : list of dict
        The manifest's experiments (``id``, ``kind`` and the kind's keys); ``file`` is not needed.
        Every id must have a frame and every frame an experiment.
    name : str
        The set's name.

    Returns
    -------
    RecordingSet

    Examples
    --------
    >>> import pandas as pd
    >>> frames = {"sv": pd.DataFrame({"voltage_V": [2.0, 4.0, 6.0], "speed_rpm": [100.0, 240.0, 380.0]})}
    >>> rs = recording_set(frames, rig={}, experiments=[{"id": "sv", "kind": "speed-vs-voltage"}])
    >>> rs.of_kind("speed-vs-voltage")[0]["speed"].round(2).tolist()
    [10.47, 25.13, 39.79]
    """
    if not hasattr(frames, "items"):
        raise InputError(f"recording_set: frames must map experiment ids to DataFrames, not {type(frames).__name__}")
    if not isinstance(experiments, list) or not experiments:
        raise InputError("recording_set: experiments: a list of the manifest's experiments (id, kind, keys) expected")
    mpath = Path(f"<{name}>")
    exps = []
    for i, e in enumerate(experiments):
        if not isinstance(e, dict) or not isinstance(e.get("id"), str):
            raise InputError(
                f"{where(mpath, experiment=f'#{i + 1}', key='id')}: every experiment needs an id (the key of its frame)"
            )
        if e["id"] not in frames:
            raise InputError(f"{where(mpath, experiment=e['id'])}: no frame for this experiment")
        exps.append({"file": f"{e['id']}.csv", **e})
    extra = set(frames) - {e["id"] for e in exps}
    if extra:
        raise InputError(f"{mpath}: frames without an experiment: {', '.join(sorted(map(str, extra)))}")
    doc = {"format": FORMAT, "name": name, "rig": rig or {}, "experiments": exps}

    def load(exp: dict, rid: str, rig: Rig):
        import pandas as pd

        frame = frames[rid]
        if not isinstance(frame, pd.DataFrame):
            raise InputError(f"{where(mpath, experiment=rid)}: a pandas DataFrame expected, not {type(frame).__name__}")
        file_at = where(mpath, experiment=rid)
        data, headers = frame_data(frame, rig, file_at)
        return Path(exp["file"]), file_at, data, headers

    return _parse_set(doc, mpath, load, needs_file=False)


def _parse_set(doc: Any, mpath: Path, load, needs_file: bool) -> RecordingSet:
    if not isinstance(doc, dict):
        raise InputError(f"{mpath}: the manifest must be a YAML mapping with keys format, name, experiments")
    for key in ("format", "name", "experiments"):
        if key not in doc:
            raise InputError(f"{where(mpath, key=key)}: missing required key")
    if doc["format"] != FORMAT:
        raise InputError(
            f"{where(mpath, key='format')}: unknown format {doc['format']!r} (this steerid reads {FORMAT!r})"
        )
    name = doc["name"]
    if not isinstance(name, str) or "\n" in name or not name.strip():
        raise InputError(f"{where(mpath, key='name')}: must be free text on one line")
    rig = read_rig(mpath, doc.get("rig") or {})
    exps = doc["experiments"]
    if not isinstance(exps, list) or not exps:
        raise InputError(f"{where(mpath, key='experiments')}: must be a list of at least one experiment")
    seen: dict[str, int] = {}
    recs = []
    for i, exp in enumerate(exps):
        recs.append(_read_experiment(mpath, rig, exp, i, seen, load))
    notes = unknown_keys(mpath, doc, tuple(recs))
    return RecordingSet(name=name, manifest=mpath, rig=rig, recordings=tuple(recs), warnings=tuple(notes))


def unknown_keys(mpath: Path, doc: dict, recs: tuple[Recording, ...]) -> list[str]:
    """A warning for every key of the manifest the format does not know, naming the nearest known one: a misspelt
    rig fact (``voltage_limt_V``) silently disables the checks that read it."""
    out = []
    rig_known = _RIG_NUMBERS + ("axis",) + RIG_EXTRA
    for k in doc:
        if k not in TOP_KEYS:
            out.append(_unknown(where(mpath, key=str(k)), str(k), TOP_KEYS))
    for k in doc.get("rig") or {}:
        if k not in rig_known:
            out.append(_unknown(where(mpath, key=f"rig.{k}"), str(k), rig_known))
    for rec in recs:
        spec = KINDS[rec.kind]
        known = EXPERIMENT_KEYS + spec.keys
        for k in rec.keys:
            if k not in known:
                out.append(
                    _unknown(
                        where(mpath, experiment=rec.id, key=str(k)), str(k), known, f"not a key of kind {rec.kind}"
                    )
                )
    return out


def _unknown(at: str, key: str, known: tuple[str, ...], what: str = "unknown key") -> str:
    import difflib

    near = difflib.get_close_matches(key, known, n=1, cutoff=0.6)
    hint = f": did you mean '{near[0]}'?" if near else f" (known: {', '.join(known)})"
    return f"{at}: {what}, kept and not read{hint}"


def read_rig(mpath: Path | str, raw: Any) -> Rig:
    """The ``rig`` block of a manifest (or of a plan): every fact a plausible positive number."""
    if not isinstance(raw, dict):
        raise InputError(f"{where(mpath, key='rig')}: must be a mapping")
    vals: dict[str, Any] = {}
    for key in _RIG_NUMBERS:
        if key in raw and raw[key] is not None:
            vals[key] = _positive(
                raw[key], f"{where(mpath, key='rig.' + key)}", limit=PLAUSIBLE[key], smallest=SMALLEST[key]
            )
    axis = raw.get("axis", "rotary")
    if axis not in ("rotary", "linear"):
        raise InputError(f"{where(mpath, key='rig.axis')}: must be 'rotary' or 'linear', not {axis!r}")
    extra = {k: v for k, v in raw.items() if k not in _RIG_NUMBERS and k != "axis"}
    for key in RIG_EXTRA:
        if key in extra and extra[key] is not None:
            _positive(extra[key], f"{where(mpath, key='rig.' + key)}")
    return Rig(axis=axis, extra=extra, **vals)


def _positive(value: Any, at: str, allow_zero: bool = False, limit: float = math.inf, smallest: float = 1e-12) -> float:
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    if not ok or value < 0 or (value == 0 and not allow_zero):
        need = "a non-negative" if allow_zero else "a positive"
        raise InputError(f"{at}: must be {need} number, not {value!r}")
    if value > limit:
        raise InputError(f"{at}: {value!r} is outside any plausible rig (at most {limit:g})")
    if not allow_zero and value < smallest:
        raise InputError(f"{at}: {value!r} is outside any plausible rig (at least {smallest:g})")
    return float(value)


def _number(value: Any, at: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(f"{at}: must be a finite number, not {value!r}")
    return float(value)


def _read_experiment(mpath: Path, rig: Rig, exp: Any, index: int, seen: dict[str, int], load) -> Recording:
    label = f"#{index + 1}"
    if not isinstance(exp, dict):
        raise InputError(f"{where(mpath, experiment=label)}: an experiment must be a mapping with file and kind")
    if "file" in exp and isinstance(exp["file"], str):
        label = f"#{index + 1} ({exp['file']})"
    for key in ("file", "kind"):
        if key not in exp or exp[key] in (None, ""):
            raise InputError(f"{where(mpath, experiment=label, key=key)}: missing required key")
    rel = exp["file"]
    if not isinstance(rel, str) or not rel.strip() or Path(rel).name in ("", ".", ".."):
        raise InputError(f"{where(mpath, experiment=label, key='file')}: must be the path of a file, not {rel!r}")
    rid = exp.get("id", str(Path(rel).with_suffix("")))
    if not isinstance(rid, str) or not rid:
        raise InputError(f"{where(mpath, experiment=label, key='id')}: must be a non-empty string")
    if rid in seen:
        raise InputError(
            f"{where(mpath, experiment=rid, key='id')}: id used twice (experiments #{seen[rid] + 1} and #{index + 1})"
        )
    seen[rid] = index
    kind = exp["kind"]
    if not isinstance(kind, str) or kind not in KINDS:
        raise InputError(
            f"{where(mpath, experiment=rid, key='kind')}: unknown kind {kind!r} (known: {', '.join(KINDS)})"
        )
    spec = KINDS[kind]
    for key in spec.keys:
        if key not in exp or exp[key] is None:
            raise InputError(f"{where(mpath, experiment=rid, key=key)}: missing required key of kind {kind}")
    for fact in spec.rig:
        if getattr(rig, fact) is None:
            import difflib

            near = difflib.get_close_matches(fact, [str(k) for k in rig.extra], n=1, cutoff=0.6)
            hint = f" (the rig block has '{near[0]}': misspelt?)" if near else ""
            raise InputError(
                f"{where(mpath, experiment=rid, key='rig.' + fact)}: kind {kind} needs this rig fact{hint}"
            )
    fpath, file_at, data, headers = load(exp, rid, rig)
    _check_columns(file_at, kind, rig, data)
    check_plausible(file_at, kind, rig, data, headers)
    keys = {k: v for k, v in exp.items() if k not in ("file", "kind", "id")}
    at = where(mpath, experiment=rid)
    _check_keys(at, kind, keys)
    controller = read_controller(at, keys["controller"]) if kind == "closed-loop" else None
    return Recording(id=rid, kind=kind, file=fpath, data=data, keys=keys, controller=controller, columns=headers)


def _check_keys(at: str, kind: str, keys: dict) -> None:
    if keys.get("started_at") is not None:
        try:
            started_at_s(keys["started_at"])
        except ValueError as exc:
            raise InputError(f"{at}: key 'started_at': {exc}") from None
    if kind == "torque-arm":
        keys["arm_length_m"] = _positive(
            keys["arm_length_m"], f"{at}: key 'arm_length_m'", limit=PLAUSIBLE["arm_length_m"]
        )
    elif kind == "guidance-sweep":
        keys["virtual_stiffness_N_per_mm"] = _positive(
            keys["virtual_stiffness_N_per_mm"],
            f"{at}: key 'virtual_stiffness_N_per_mm'",
            limit=PLAUSIBLE["virtual_stiffness_N_per_mm"],
        )
        comp = keys["compensation"]
        if not isinstance(comp, dict):
            raise InputError(f"{at}: key 'compensation': must be a mapping with inertia_mass_kg and delay_ms")
        for sub in ("inertia_mass_kg", "delay_ms"):
            if sub not in comp:
                raise InputError(f"{at}: key 'compensation.{sub}': missing required key")
            comp[sub] = _positive(comp[sub], f"{at}: key 'compensation.{sub}'", allow_zero=True, limit=PLAUSIBLE[sub])
    elif kind == "feedback-sweep":
        keys["amplitude_N"] = _positive(keys["amplitude_N"], f"{at}: key 'amplitude_N'", limit=PLAUSIBLE["amplitude_N"])
        keys["offset_N"] = _number(keys["offset_N"], f"{at}: key 'offset_N'")


def read_controller(at: str, raw: Any) -> Controller:
    """A closed-loop experiment's ``controller`` block (``at`` names it in errors)."""
    if not isinstance(raw, dict):
        raise InputError(f"{at}: key 'controller': must be a mapping with kp, ki, kd, rate_hz")
    vals = {}
    for key in ("kp", "ki", "kd"):
        if key not in raw:
            raise InputError(f"{at}: key 'controller.{key}': missing required key")
        vals[key] = _positive(raw[key], f"{at}: key 'controller.{key}'", allow_zero=True, limit=PLAUSIBLE["gain"])
    if "rate_hz" not in raw:
        raise InputError(f"{at}: key 'controller.rate_hz': missing required key")
    vals["rate_hz"] = _positive(raw["rate_hz"], f"{at}: key 'controller.rate_hz'", limit=PLAUSIBLE["rate_hz"])
    prof = raw.get("profile")
    if prof is not None:
        if not isinstance(prof, dict):
            raise InputError(f"{at}: key 'controller.profile': must be a mapping")
        for sub in ("max_speed_rad_per_s", "max_accel_rad_per_s2"):
            if sub not in prof:
                raise InputError(f"{at}: key 'controller.profile.{sub}': missing required key")
        prof = Profile(
            _positive(
                prof["max_speed_rad_per_s"],
                f"{at}: key 'controller.profile.max_speed_rad_per_s'",
                limit=PLAUSIBLE["speed"],
            ),
            _positive(
                prof["max_accel_rad_per_s2"],
                f"{at}: key 'controller.profile.max_accel_rad_per_s2'",
                limit=PLAUSIBLE["accel"],
            ),
        )
    deriv = raw.get("derivative", "error")
    if deriv not in ("error", "measurement"):
        raise InputError(f"{at}: key 'controller.derivative': must be 'error' or 'measurement', not {deriv!r}")
    aw = raw.get("anti_windup", "conditional")
    if aw not in ("conditional", "none"):
        raise InputError(f"{at}: key 'controller.anti_windup': must be 'conditional' or 'none', not {aw!r}")
    return Controller(profile=prof, derivative=deriv, anti_windup=aw, **vals)


def read_csv(fpath: Path, rig: Rig, at: str | None = None) -> tuple[dict[str, np.ndarray], dict[str, str]]:
    """Read one data file; returns quantity -> SI array and quantity -> header.

    ``at`` starts every error message (manifest, experiment and file); default: the file.
    """
    at = at or str(fpath)
    size = fpath.stat().st_size
    if size > MAX_FILE_BYTES:
        raise InputError(
            f"{at}: {size / 2**20:.0f} MiB: steerid reads data files of up to {MAX_FILE_BYTES / 2**20:.0f} "
            "MiB (some 40 million rows of three columns); cut the log into experiments of their own"
        )
    if size <= PLAIN_MAX_BYTES:
        plain = _read_plain(fpath)
        if plain is not None:
            return frame_data(plain, rig, at, owned=True)
    import pandas as pd  # (here, not at the top: 0.5 s of every command's start-up, and a plain file needs none)

    if size > NUMERIC_FIRST_BYTES:
        # read straight to float64 (8 bytes a value, not a Python string each; 3.5 ms for a 10,000-row log where
        # text and its conversion take 38); a file that does not parse so, or holds a non-finite value, is read
        # again as text to name the row and the value
        try:
            frame = _read_frame(fpath, dtype=np.float64, na_filter=False)
            if len(frame) and all(_all_finite(frame[c].to_numpy()) for c in frame.columns):
                return frame_data(frame, rig, at, owned=True)
        except (ValueError, TypeError, pd.errors.ParserError, pd.errors.ParserWarning, UnicodeDecodeError):
            pass
    try:
        frame = _read_frame(fpath, dtype=str, keep_default_na=False)
    except pd.errors.ParserWarning:
        raise InputError(f"{at}: {_ragged_line(fpath)}") from None
    except UnicodeDecodeError:
        raise InputError(f"{at}: not UTF-8 text") from None
    except pd.errors.EmptyDataError:
        raise InputError(f"{at}: empty file (expected one header row and data rows)") from None
    except pd.errors.ParserError as exc:
        raise InputError(f"{at}: not a CSV file this format allows: {exc}") from None
    return frame_data(frame, rig, at)


def _read_plain(fpath: Path) -> dict[str, np.ndarray] | None:
    """A plain file (a header of distinct unquoted names, then rows of finite numbers, as many as the header has
    names) read by numpy alone: header name -> float64 column. ``None`` for anything else, which the pandas
    reader then reads or names (quotes, ragged rows, text, non-finite values, no rows). Both parse a number to
    the same double (tested)."""
    try:
        with open(fpath, encoding="utf-8-sig", newline="") as fh:
            header = fh.readline()
            if '"' in header or not header.strip():
                return None
            names = [n.strip() for n in header.rstrip("\r\n").split(",")]
            if not all(names) or len(set(names)) != len(names):
                return None
            with warnings.catch_warnings():
                warnings.simplefilter("error")  # numpy warns (not raises) on a file with no data rows
                table = np.loadtxt(fh, delimiter=",", comments=None, ndmin=2, dtype=np.float64)
    except (ValueError, UnicodeDecodeError, UserWarning):
        return None
    if table.shape[0] == 0 or table.shape[1] != len(names) or not _all_finite(table):
        return None
    cols = np.ascontiguousarray(table.T)
    return {n: cols[j] for j, n in enumerate(names)}


def _read_frame(fpath: Path, **kw) -> pd.DataFrame:
    """The file under the format's CSV rules; a row with more fields than the header raises pandas'
    ParserWarning as an error (pandas would drop the extra fields)."""
    import pandas as pd

    with warnings.catch_warnings():
        warnings.simplefilter("error", pd.errors.ParserWarning)
        return pd.read_csv(fpath, sep=",", header=0, index_col=False, encoding="utf-8", skipinitialspace=True, **kw)


def _ragged_line(fpath: Path) -> str:
    """Which line has more fields than the header (what pandas warns about without saying where)."""
    with open(fpath, encoding="utf-8-sig", newline="") as fh:
        rows = csv.reader(fh)
        header = next(rows, [])
        for i, row in enumerate(rows, start=2):
            if len(row) > len(header):
                return (
                    f"line {i} has {len(row)} fields, the header {len(header)} "
                    f"({', '.join(header)}): a row cannot have more fields than the header has columns"
                )
    return "a row has more fields than the header has columns"


def _shown(value) -> str:
    """A cell as a user wrote it: text quoted, a number plainly (never numpy's ``np.float64(nan)``)."""
    if isinstance(value, (str, bytes)):
        return repr(value if isinstance(value, str) else value.decode(errors="replace"))
    if value is None or type(value).__name__ in ("NAType", "NaTType"):
        return "empty"
    try:
        return f"{float(value):g}"
    except (TypeError, ValueError):
        return repr(str(value))


def _all_finite(v: np.ndarray) -> bool:
    """Every value finite and within MAX_MAGNITUDE, without a temporary array of the column's size."""
    if v.dtype.kind not in "biuf" or not len(v):
        return False
    lo, hi = float(np.min(v)), float(np.max(v))  # nan propagates into both
    return math.isfinite(lo) and math.isfinite(hi) and -MAX_MAGNITUDE <= lo and hi <= MAX_MAGNITUDE


def frame_data(
    frame: pd.DataFrame | dict[str, np.ndarray], rig: Rig, at: str, owned: bool = False
) -> tuple[dict[str, np.ndarray], dict[str, str]]:
    """The columns of ``frame`` (a DataFrame of text as read from a CSV or of numbers, or header -> float64
    column) checked and in SI: quantity -> array, quantity -> header. ``owned``: the frame is the reader's own
    (its float columns may be converted in place, so a big file needs no second copy); a user's frame is never
    changed."""
    if isinstance(frame, dict):
        columns = list(frame.items())
        rows = len(columns[0][1]) if columns else 0
    else:
        columns = [(c, frame.iloc[:, j].to_numpy()) for j, c in enumerate(frame.columns)]
        rows = len(frame)
    if rows == 0:
        raise InputError(f"{at}: no data rows below the header")
    data: dict[str, np.ndarray] = {}
    headers: dict[str, str] = {}
    for orig, raw in columns:
        name = str(orig).strip()
        col = parse_column(name)
        if col is None:
            raise InputError(f"{at}: column '{name}': {explain_bad_column(name)}")
        if col.quantity in data:
            raise InputError(
                f"{at}: column '{name}': quantity '{col.quantity}' appears twice (also as '{headers[col.quantity]}')"
            )
        try:
            factor = si_factor(col, rig.axis, rig.encoder_counts_per_rev)
        except ValueError as exc:
            raise InputError(f"{at}: column '{name}': {exc}") from None
        if raw.dtype == np.float64 and _all_finite(raw):  # numbers already: no copy, no mask
            values = raw
            bad = None
        else:
            import pandas as pd

            series = pd.Series(raw)
            if series.dtype.kind not in "biuf":  # text as read from a CSV
                series = series.astype(str).str.strip()
            values = pd.to_numeric(series, errors="coerce").to_numpy(dtype=float)
            bad = ~np.isfinite(values) | (np.abs(values) > MAX_MAGNITUDE)
        if bad is not None and bad.any():
            row = int(np.argmax(bad))
            raise InputError(
                f"{at}: column '{name}': row {row + 1} (line {row + 2}): "
                f"value {_shown(raw[row])} is not a finite number of at most {MAX_MAGNITUDE:g}"
            )
        if factor == 1.0:
            si = values if (owned or values is not raw) else values.copy()
        elif owned and values.flags.writeable:
            si = values
            si *= factor  # the reader's own column: converted in place
        else:
            si = values * factor
        if not _all_finite(si):
            row = int(np.argmax(~np.isfinite(si)))
            raise InputError(
                f"{at}: column '{name}': row {row + 1} (line {row + 2}): value {_shown(raw[row])} is not "
                "finite in SI units"
            )
        data[col.quantity] = si
        headers[col.quantity] = name
    if "time" in data:
        dt = np.diff(data["time"])
        if (dt <= 0).any():
            row = int(np.argmax(dt <= 0)) + 1
            raise InputError(
                f"{at}: column '{headers['time']}': row {row + 1} (line {row + 2}): "
                f"time does not increase ({data['time'][row - 1]:g} s then {data['time'][row]:g} s)"
            )
    return data, headers


ENCODER_COUNT_RATE_HZ = 10e6  # a quadrature counter's ceiling, unless the rig states encoder_max_count_rate_Hz
CURRENT_MARGIN = 2.2  # a reversal can draw (V + K w) / R, about twice the stall current V / R
LINEAR_SPEED_LIMIT = 20.0  # m/s: beyond any steering rack or linear bench


def _peak(values: np.ndarray) -> tuple[int, float]:
    row = int(np.argmax(np.abs(values)))
    return row, float(values[row])


SPIKE_RUN = 3  # samples beyond a rig's limit in runs this short are input spikes (counted, repaired)
SPIKE_SHARE_MAX = 0.1  # ... as long as they are at most this share of the log


def spikes_only(beyond: np.ndarray) -> bool:
    """Whether the samples marked ``beyond`` are isolated spikes: runs of at most SPIKE_RUN samples, at most
    SPIKE_SHARE_MAX of the log (an input outlier the fits repair and count, not a wrong unit or rig fact)."""
    if not beyond.any():
        return True
    if beyond.mean() > SPIKE_SHARE_MAX:
        return False
    edges = np.diff(np.concatenate([[0], beyond.astype(np.int8), [0]]))
    return int(np.max(np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1))) <= SPIKE_RUN


def check_plausible(at: str, kind: str, rig: Rig, data: dict, headers: dict) -> None:
    """Signals the rig cannot have produced, by its stated facts: a voltage beyond voltage_limit_V (10 %
    margin; not a generator's, which the motor makes), a current beyond the stated drive limit
    (``rig.current_limit_A``) or twice the stall current voltage_limit_V / motor_resistance_ohm, an effort beyond
    ``rig.effort_limit``, a speed the encoder cannot count, a position stepping in another unit's counts. An
    InputError naming the column, the peak and its row, and the likely cause. Isolated spikes beyond a limit in a
    log (:func:`spikes_only`) are not an error: the fits count and repair them (input outliers)."""

    def fail(q: str, row: int, value: float, limit: str, cause: str) -> None:
        raise InputError(f"{at}: column '{headers[q]}': row {row + 1} (line {row + 2}): {value:.6g} {limit}; {cause}")

    logged = "time" in data

    def beyond(q: str, lim: float) -> int | None:
        """The row of the worst sample beyond ``lim`` that is not an isolated spike, else None."""
        x = np.abs(data[q])
        over = x > lim
        if not over.any() or (logged and spikes_only(over)):
            return None
        return int(np.argmax(x))

    vmax = rig.voltage_limit_V
    if "voltage" in data and vmax and kind != "generator":
        row = beyond("voltage", 1.1 * vmax)
        if row is not None:
            v = float(data["voltage"][row])
            cause = (
                "logged in mV? (steerid import: give the channel scale 0.001)"
                if abs(v) / 1000 <= 1.1 * vmax
                else "a voltage in other units, or a wrong rig.voltage_limit_V?"
            )
            fail("voltage", row, v, f"V is beyond the rig's voltage_limit_V {vmax:g} V (+10 %)", cause)
    if "current" in data:
        stated = _rig_number(rig, "current_limit_A")
        limit = (
            stated * 1.1
            if stated
            else (CURRENT_MARGIN * vmax / rig.motor_resistance_ohm if vmax and rig.motor_resistance_ohm else None)
        )
        row = beyond("current", limit) if limit else None
        if row is not None:
            i = float(data["current"][row])
            what = (
                f"A is beyond the rig's current_limit_A {stated:g} A (+10 %)"
                if stated
                else f"A is beyond {CURRENT_MARGIN:g} x the stall current voltage_limit_V / motor_resistance_ohm "
                f"({vmax / rig.motor_resistance_ohm:.4g} A)"
            )
            cause = (
                "logged in mA? (steerid import: give the channel scale 0.001)"
                if abs(i) / 1000 <= limit
                else "a current in other units, or a wrong rig fact?"
            )
            fail("current", row, i, what, cause)
    if rig.effort_limit:
        for q in ("torque", "force"):
            row = beyond(q, 1.1 * rig.effort_limit) if q in data else None
            if row is not None:
                fail(
                    q,
                    row,
                    float(data[q][row]),
                    f"is beyond the rig's effort_limit {rig.effort_limit:g} (+10 %) in more than isolated spikes",
                    "an effort in other units (N mm, kN), or a wrong rig.effort_limit?",
                )
    if "position" in data and "time" in data and len(data["time"]) > 1:
        w = _step_speeds(data["time"], data["position"])
        if rig.linear:
            limit, what = LINEAR_SPEED_LIMIT, f"m/s between rows is beyond any linear axis ({LINEAR_SPEED_LIMIT:g} m/s)"
        elif rig.encoder_counts_per_rev:
            rate = _rig_number(rig, "encoder_max_count_rate_Hz") or ENCODER_COUNT_RATE_HZ
            limit = rate * 2 * np.pi / rig.encoder_counts_per_rev
            what = (
                f"rad/s between rows is beyond what the encoder can count ({rate:g} counts/s at "
                f"{rig.encoder_counts_per_rev:g} counts/rev: {limit:.4g} rad/s)"
            )
        else:
            limit = None
        if limit is not None and np.max(w) > limit:
            row = int(np.argmax(w)) + 1
            fail(
                "position",
                row,
                float(w[row - 1]),
                what,
                "the position in other units than its column says (counts as rad? mm as m?)",
            )
        if not rig.linear and rig.encoder_counts_per_rev:
            _check_count_steps(at, rig, data["position"], headers["position"])


# the units a rotary position may have been logged in, as (name, its size in rad): what one encoder count reads as
ROTARY_UNITS = (("rad", 1.0), ("deg", math.pi / 180.0), ("rev", 2.0 * math.pi), ("counts", None))
COUNT_TOL = 0.02  # a position's steps are whole counts of a unit when they miss by at most this share


def _count_unit(diffs: np.ndarray, cpr: float) -> str | None:
    """The unit (of ROTARY_UNITS) in which a position's sample-to-sample steps are whole encoder counts, where one
    is (an encoder's position changes by whole counts, whatever unit the logger wrote them in); None when the
    steps are not whole counts of any (a filtered or interpolated position)."""
    q = 2.0 * math.pi / cpr  # one count in rad
    # one count as the column's numbers would read it in each unit, the largest first (whole multiples of a larger
    # step are whole multiples of a step that divides it too: counts of 1 are 4096 counts of 1/4096 rev)
    steps = sorted(((name, 1.0 if size is None else q / size) for name, size in ROTARY_UNITS), key=lambda x: -x[1])
    for name, step in steps:
        k = diffs / step
        small = np.abs(k) <= 1e4
        if small.sum() < 20 or np.median(np.abs(k[small])) < 0.5:
            continue
        if float(np.median(np.abs(k[small] - np.round(k[small])))) <= COUNT_TOL:
            return name
    return None


def _check_count_steps(at: str, rig: Rig, pos: np.ndarray, header: str) -> None:
    """A rotary position (``pos`` in rad, as read) whose steps are whole encoder counts of another unit than its
    column's (degrees or counts logged as rad): an InputError naming the column and the likely unit."""
    from ..core.units import parse_column

    col = parse_column(header)
    unit = col.unit if col is not None else "rad"
    size = dict(ROTARY_UNITS)
    if unit not in size:
        return
    d = np.diff(np.asarray(pos, float))
    d = d[d != 0]
    if d.size < 20:
        return
    q = 2.0 * math.pi / rig.encoder_counts_per_rev
    raw = d / (size[unit] or q)  # the steps in the column's own numbers
    found = _count_unit(raw, rig.encoder_counts_per_rev)
    if found is None or found == unit:
        return
    step = 1.0 if size[found] is None else q / size[found]
    own = 1.0 if size[unit] is None else q / size[unit]
    if abs(step / own - 1.0) < 0.05:  # (one count/rev: a count is a revolution; the same steps)
        return
    raise InputError(
        f"{at}: column '{header}': the position steps in whole multiples of {step:.6g}, one encoder "
        f"count ({rig.encoder_counts_per_rev:g} counts/rev) in {found}, not in {unit}: the position is "
        f"logged in {found}; name the column position_{found}"
    )


def _step_speeds(t: np.ndarray, pos: np.ndarray, chunk: int = 1 << 20) -> np.ndarray:
    """|position change| / time step between rows, in float32 blocks (a 10-million-row file's check
    needs no temporaries of its size in float64)."""
    out = np.empty(len(t) - 1, np.float32)
    for a in range(0, len(t) - 1, chunk):
        b = min(a + chunk, len(t) - 1)
        out[a:b] = np.abs(np.diff(pos[a : b + 1])) / np.diff(t[a : b + 1])
    return out


def _rig_number(rig: Rig, key: str) -> float | None:
    v = rig.extra.get(key) if rig.extra else None
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0 else None


def _check_columns(at: str, kind: str, rig: Rig, data: dict) -> None:
    spec = KINDS[kind]
    need = list(spec.columns)
    if kind == "effort-log":
        need.append("force" if rig.linear else "torque")
    missing = [q for q in need if q not in data]
    if missing:
        raise InputError(
            f"{at}: kind {kind} needs column(s) "
            f"{', '.join(q + '_<unit>' for q in missing)}; the file has {', '.join(data)}"
        )
