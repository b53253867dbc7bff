"""Mutation fuzzing of recording sets and of every YAML input.

A case takes a small valid input (a cut-down copy of the shipped example and bench sets, or one
of the YAML files the commands read), applies one to three random mutations of the kinds a
damaged or hand-edited file shows (bytes flipped, truncated, lines deleted, swapped or
duplicated, headers renamed, cells set to nan, inf, 1e308, 1e-320 or text, manifest and YAML
values of the wrong type, keys removed, files replaced by folders or emptied), and runs the
reader, and for some accepted cases the fit. Anything but success or steerid's own error is a
crash: the case's seed and mutations are reported so that it can be replayed.

``python tests/support/fuzz.py N [first_seed]`` runs N cases from the command line (``make fuzz``).
"""

from __future__ import annotations

import random
import shutil
import sys
import traceback
from dataclasses import dataclass, field
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from steerid.errors import SteeridError  # noqa: E402
from steerid.io.yamlio import parse  # noqa: E402

EXAMPLE = ROOT / "recordings" / "example"
BENCH = ROOT / "recordings" / "bench-example"
MAX_ROWS = 240
# one experiment of every kind of the format, by id
PICK = {
    EXAMPLE: (
        "speed-sweep",
        "generator",
        "torque-arm",
        "breakaway-1",
        "step-04p0V-1",
        "ol-06V",
        "loaded-breakaway",
        "closed-loop",
    ),
    BENCH: ("ratio", "uncompensated", "feedback"),
}
CELLS = (
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-320",
    "abc",
    "",
    "1,5",
    " 3 ",
    "0x10",
    "1e999",
    "--1",
    "NaN",
    "\u00e9",
    "9" * 400,
)
VALUES = (
    None,
    True,
    False,
    0,
    -1,
    1e308,
    -1e308,
    1e-320,
    float("nan"),
    float("inf"),
    "",
    "text",
    [],
    [1, 2],
    {},
    {"a": 1},
    "1e3",
    10**30,
    -0.0,
    "rotary",
    "linear",
    "steerid/1",
    "counts",
)


def yaml_text(doc, **options):
    """yaml.safe_dump through libyaml's emitter where PyYAML has it (the campaign writes thousands)."""
    return yaml.dump(doc, Dumper=getattr(yaml, "CSafeDumper", yaml.SafeDumper), **options)


def base_set_entries() -> list[str]:
    """The ids of the base set's experiments, in order."""
    return [i for ids in PICK.values() for i in ids]


def base_set() -> dict[str, bytes]:
    """The small valid set every recording case starts from: relative path -> bytes."""
    files: dict[str, bytes] = {}
    entries = []
    rig = {}
    for src, ids in PICK.items():
        man = parse((src / "manifest.yaml").read_text())
        rig.update(man.get("rig") or {})
        by_id = {e.get("id", Path(e["file"]).with_suffix("").as_posix()): e for e in man["experiments"]}
        for i in ids:
            e = dict(by_id[i])
            lines = (src / e["file"]).read_text().splitlines(keepends=True)[: MAX_ROWS + 1]
            rel = f"{src.name}/{e['file']}"
            files[rel] = "".join(lines).encode()
            entries.append({**e, "file": rel, "id": i})
    files["manifest.yaml"] = yaml_text(
        {"format": "steerid/1", "name": "fuzz", "rig": rig, "experiments": entries}, sort_keys=False
    ).encode()
    return files


# --- mutations ----------------------------------------------------------------------------------


def leaves(doc, path=()):
    """Every (path, value) of a YAML tree, mappings and lists included."""
    yield path, doc
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from leaves(v, path + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from leaves(v, path + (i,))


def set_at(doc, path, value, delete=False):
    if not path:
        return value
    node = doc
    for k in path[:-1]:
        node = node[k]
    if delete:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return doc


def mutate_yaml(text: bytes, rng: random.Random) -> tuple[bytes, str]:
    """A structural mutation of a YAML document (or a byte-level one when it no longer parses)."""
    try:
        doc = parse(text)
    except yaml.YAMLError:
        return mutate_bytes(text, rng)
    spots = list(leaves(doc))
    path, old = rng.choice(spots)
    op = rng.random()
    if op < 0.15 and path:
        doc = set_at(doc, path, None, delete=True)
        what = f"deleted {'.'.join(map(str, path))}"
    elif op < 0.25 and isinstance(old, dict):
        old[rng.choice(["x", "file", "kind", "id", "value", "unit", "std", "name"])] = rng.choice(VALUES)
        what = f"added a key under {'.'.join(map(str, path)) or 'the root'}"
    elif op < 0.35 and isinstance(old, (int, float)) and not isinstance(old, bool):
        new = old * rng.choice([-1, 0, 1e6, 1e-6, 1e300, float("nan")])
        doc = set_at(doc, path, new)
        what = f"{'.'.join(map(str, path))}: {old!r} -> {new!r}"
    else:
        new = rng.choice(VALUES)
        doc = set_at(doc, path, new)
        what = f"{'.'.join(map(str, path)) or 'the root'} -> {new!r}"
    return yaml_text(doc, sort_keys=False, allow_unicode=True).encode(), what


def mutate_bytes(data: bytes, rng: random.Random) -> tuple[bytes, str]:
    b = bytearray(data)
    op = rng.randrange(3)
    if op == 0 and b:
        n = rng.randint(1, 4)
        for _ in range(n):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b), f"{n} bytes flipped"
    if op == 1:
        k = rng.randrange(len(b) + 1)
        return bytes(b[:k]), f"truncated at byte {k}"
    k = rng.randrange(len(b) + 1)
    junk = bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
    return bytes(b[:k]) + junk + bytes(b[k:]), f"{len(junk)} bytes inserted"


def mutate_csv(data: bytes, rng: random.Random) -> tuple[bytes, str]:
    lines = data.decode("utf-8", "replace").split("\n")
    op = rng.randrange(7)
    if op == 0 and len(lines) > 2:
        i = rng.randrange(len(lines))
        del lines[i]
        what = f"line {i + 1} deleted"
    elif op == 1 and len(lines) > 3:
        i, j = rng.sample(range(len(lines)), 2)
        lines[i], lines[j] = lines[j], lines[i]
        what = f"lines {i + 1} and {j + 1} swapped"
    elif op == 2:
        i = rng.randrange(len(lines))
        lines.insert(i, lines[i])
        what = f"line {i + 1} duplicated"
    elif op == 3:
        cols = lines[0].split(",")
        i = rng.randrange(len(cols))
        new = rng.choice(
            [
                "time_s",
                "time_ms",
                "voltage_V",
                "position_counts",
                "position",
                "speed_furlongs",
                "",
                "voltage_V_V",
                "x",
                cols[(i + 1) % len(cols)],
                cols[i].upper(),
                "mass_kg",
                "\ufeffvoltage_V",
            ]
        )
        cols[i] = new
        lines[0] = ",".join(cols)
        what = f"header column {i + 1} -> {new!r}"
    elif op == 4 and len(lines) > 2:
        i = rng.randrange(1, len(lines))
        cells = lines[i].split(",")
        j = rng.randrange(len(cells))
        cells[j] = rng.choice(CELLS)
        lines[i] = ",".join(cells)
        what = f"line {i + 1} cell {j + 1} -> {cells[j]!r}"
    elif op == 5:
        i = rng.randrange(len(lines))
        lines[i] = lines[i] + rng.choice([",", ",1", ";", "\r", " "])
        what = f"line {i + 1} got a trailing extra"
    else:
        return mutate_bytes(data, rng)
    return "\n".join(lines).encode("utf-8", "surrogateescape"), what


@dataclass
class Case:
    seed: int
    mutations: list[str] = field(default_factory=list)
    outcome: str = ""  # accepted | rejected | crash
    message: str = ""


def make_case(base: dict[str, bytes], seed: int, folder: Path) -> Case:
    """Write the mutated set of ``seed`` into ``folder``."""
    rng = random.Random(seed)
    files = dict(base)
    case = Case(seed)
    special = []
    for _ in range(rng.choice((1, 1, 2, 3))):
        name = "manifest.yaml" if rng.random() < 0.35 else rng.choice(sorted(files))
        r = rng.random()
        if r < 0.04:
            special.append(("folder", name))
            case.mutations.append(f"{name}: replaced by a folder")
            continue
        if r < 0.08:
            files[name] = b""
            case.mutations.append(f"{name}: emptied")
            continue
        if name == "manifest.yaml":
            files[name], what = mutate_yaml(files[name], rng)
        else:
            files[name], what = mutate_csv(files[name], rng)
        case.mutations.append(f"{name}: {what}")
    shutil.rmtree(folder, ignore_errors=True)
    for rel, data in files.items():
        p = folder / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(data)
    for kind, name in special:
        p = folder / name
        if not p.is_dir():
            p.unlink(missing_ok=True)
            p.mkdir(parents=True)
    return case


def _fit(rset) -> None:
    """The fit this set supports: the motor's, else the bench's."""
    from steerid.motor.fit import fit_motor

    kinds = rset.kinds()
    if kinds & {"speed-vs-voltage", "generator", "torque-arm", "breakaway", "motor-step"}:
        fit_motor(rset)
    elif kinds & {"guidance-sweep", "feedback-sweep", "ratio-sweep"}:
        from steerid.bench.calibrate import calibrate

        calibrate(rset)


def run_case(base, seed: int, folder: Path, fit: bool = False) -> Case:
    from steerid.io.recordings import read_set

    case = make_case(base, seed, folder)
    try:
        rset = read_set(folder)
        if fit:
            _fit(rset)
        case.outcome = "accepted"
    except SteeridError as exc:
        case.outcome, case.message = "rejected", str(exc)
        if not str(exc).strip():
            case.outcome, case.message = "crash", "an empty error message"
    except Exception:  # noqa: BLE001 - what the fuzzer is for
        case.outcome, case.message = "crash", traceback.format_exc(limit=6)
    return case


# --- YAML inputs ----------------------------------------------------------------------------------


def yaml_inputs() -> dict[str, tuple[bytes, object]]:
    """Every YAML a command reads: a valid instance of each and how the command reads it (path -> anything)."""
    from steerid.batch.config import parse_batch_config as batch_config
    from steerid.ingest.build import build
    from steerid.ingest.mapping import read_map
    from steerid.io.models import read_model
    from steerid.io.recordings import load_yaml
    from steerid.simulation.plan import simulate_plan
    from steerid.tune.document import read_config
    from steerid.tune.scenario import Scenario

    ref = ROOT / "tests" / "reference_outputs"
    model = read_model(ROOT / "configs" / "example-model.yaml")

    def plan(path):
        doc = load_yaml(path, "plan")
        return simulate_plan(model if not (isinstance(doc, dict) and "bench" in doc) else None, doc, str(path))

    return {
        "motor.yaml": ((ref / "example-motor.yaml").read_bytes(), read_model),
        "model.yaml": ((ref / "example-model.yaml").read_bytes(), read_model),
        "diagnosis.yaml": ((ref / "emps-diagnosis.yaml").read_bytes(), read_model),
        "tune.yaml": (TUNE, lambda path: read_config(path, Scenario())),
        "batch.yaml": (BATCH, lambda path: batch_config(load_yaml(path, "batch config"), path)),
        "plan.yaml": (PLAN, plan),
        "import.yaml": (IMPORT_MAP, lambda path: build(read_map(path))),
    }


TUNE = b"""scenario: {targets: [[0.5, 10.0], [4.0, -20.0]], duration_s: 8}
controller: {rate_hz: 20, derivative_filter_s: 0.0, profile: {max_speed_rad_per_s: 30, max_accel_rad_per_s2: 60}}
weights: {Q: 1.0, R: auto}
initial: {kp: 1.5, ki: 1.0, kd: 0.1}
voltage_limit_V: 24
robustness: {perturbation: 0.2}
constraints: {gain_margin_dB: 6, phase_margin_deg: 45, peak_sensitivity: 2}
"""

BATCH = b"""steps: [fit-motor, fit-load, diagnose, tune-pid, calibrate-bench]
workers: 2
options:
  diagnose: {max_effects: 1, holdout: [ol-04V]}
  calibrate-bench: {pvc_threshold: 0.05}
checks:
  fit-motor: {within_pct: {motor.K: 3}, max: {motor.tau: 0.1}}
  diagnose: {allowed_causes: [none, dead-time]}
  tune-pid: {max: {metrics.rise_time_s: 0.5}, min: {margins.phase_margin_deg: 40}}
sets:
  "rig-b*": {steps: [fit-motor], checks: {fit-motor: {max: {motor.R: 2}}}}
"""

PLAN = b"""name: fuzz-plan
seed: 3
rig: {gear_ratio: 5.0, encoder_counts_per_rev: 4096, voltage_limit_V: 24, motor_resistance_ohm: 1.05}
experiments:
  - {kind: speed-vs-voltage, id: sv, voltages_V: [2, 6, 10]}
  - {kind: generator, id: gen, duration_s: 1}
  - {kind: torque-arm, id: arm, masses_kg: [0.1, 0.2], arm_length_m: 0.2}
  - {kind: breakaway, id: brk}
  - {kind: motor-step, id: step, voltages_V: [4], duration_s: 0.2}
  - {kind: open-loop-step, id: ol, sequence: [[6.0, 0.5], [0.0, 0.5]]}
  - {kind: closed-loop, id: cl, targets: [[0.2, 5.0]], duration_s: 1.0,
     controller: {kp: 1.5, ki: 1.0, kd: 0.1, rate_hz: 20}}
"""


IMPORT_MAP = b"""format: steerid-import/1
name: fuzz-import
rig: {gear_ratio: 5.0, encoder_counts_per_rev: 4096, voltage_limit_V: 24}
experiments:
  - id: sv
    kind: speed-vs-voltage
    source: sv.csv
    columns: {voltage_V: {channel: U, scale: 1.0}, speed_rpm: {channel: n}}
  - id: step
    kind: motor-step
    source: step.csv
    window_s: [0.0, 0.5]
    columns: {time_s: {channel: t}, voltage_V: {channel: U}, position_counts: {channel: x}}
"""


def run_yaml_case(name: str, data: bytes, reader, seed: int, folder: Path) -> Case:
    rng = random.Random(seed)
    case = Case(seed)
    for _ in range(rng.choice((1, 1, 2))):
        if rng.random() < 0.2:
            data, what = mutate_bytes(data, rng)
        else:
            data, what = mutate_yaml(data, rng)
        case.mutations.append(f"{name}: {what}")
    folder.mkdir(parents=True, exist_ok=True)
    p = folder / name
    p.write_bytes(data)
    if name == "import.yaml":
        (folder / "sv.csv").write_text("U,n\n1,100\n2,200\n3,300\n")
        (folder / "step.csv").write_text("t,U,x\n" + "".join(f"{i / 100},{5 if i else 0},{i * i}\n" for i in range(60)))
    try:
        reader(p)
        case.outcome = "accepted"
    except SteeridError as exc:
        case.outcome, case.message = "rejected", str(exc)
    except Exception:  # noqa: BLE001
        case.outcome, case.message = "crash", traceback.format_exc(limit=6)
    return case


def campaign(n: int, first: int, folder: Path, fit_every: int = 4, yaml_share: float = 0.25):
    """``n`` cases from seed ``first``: (cases, crashes). A share of them mutate the YAML inputs."""
    base = base_set()
    inputs = yaml_inputs()
    names = sorted(inputs)
    cases, crashes = [], []
    accepted = 0
    for seed in range(first, first + n):
        if random.Random(seed * 7919).random() < yaml_share:
            name = names[seed % len(names)]
            c = run_yaml_case(name, inputs[name][0], inputs[name][1], seed, folder / f"y{seed % 4}")
            c.mutations.insert(0, f"[{name}]")
        else:
            c = run_case(base, seed, folder / "set", fit=False)
            if c.outcome == "accepted":
                accepted += 1
                if accepted % fit_every == 0:
                    c = run_case(base, seed, folder / "set", fit=True)
                    c.mutations.insert(0, "[read and fit]")
        cases.append(c)
        if c.outcome == "crash":
            crashes.append(c)
    return cases, crashes


def _last(tb: str) -> str:
    """The innermost frame and the exception of a traceback, in two lines."""
    lines = [line for line in tb.strip().splitlines() if line.strip()]
    frames = [line.strip() for line in lines if line.strip().startswith("File ")]
    return f"  {frames[-1] if frames else ''}\n  {lines[-1] if lines else ''}"


def report(cases, crashes, limit: int = 20, full: bool = True) -> str:
    n = len(cases)
    acc = sum(c.outcome == "accepted" for c in cases)
    fits = sum(c.mutations and c.mutations[0] == "[read and fit]" for c in cases)
    lines = [
        f"{n} cases: {acc} accepted ({fits} of them fitted), {n - acc - len(crashes)} rejected with "
        f"steerid's own error, {len(crashes)} crashes"
    ]
    for c in crashes[:limit]:
        lines.append(f"- seed {c.seed}: {'; '.join(c.mutations)}\n{c.message if full else _last(c.message)}")
    return "\n".join(lines)


if __name__ == "__main__":
    import tempfile
    import time

    n = int(sys.argv[1]) if len(sys.argv) > 1 else 20000
    first = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as td:
        cases, crashes = campaign(n, first, Path(td))
    print(report(cases, crashes, limit=200, full=False))
    print(f"{time.perf_counter() - t0:.0f} s")
    sys.exit(1 if crashes else 0)
