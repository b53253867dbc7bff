"""Hostile input: mutation fuzzing of the shipped sets and of every YAML input, and
property-based tests (hypothesis) of the reader and the YAML readers.

Whatever the input, a reader (and, for every fourth accepted set, the fit) ends in success or in
steerid's own error naming where; never another exception. ``make test`` runs a fixed-seed
campaign of 1,000 cases; ``make fuzz`` (``STEERID_FUZZ_CASES``, default 20,000) the long one.
"""

import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from support import fuzz
from steerid.errors import InputError, SteeridError
from steerid.io.models import read_model
from steerid.io.recordings import read_set
from steerid.io.yamlio import parse

CASES = int(os.environ.get("STEERID_FUZZ_CASES", "1000"))
FIRST = int(os.environ.get("STEERID_FUZZ_FIRST", "1"))
SCALE = int(os.environ.get("STEERID_FUZZ_EXAMPLES", "1"))  # `make fuzz`: ten times the property examples


@pytest.mark.slow
def test_mutated_sets_and_yaml_inputs_never_crash(tmp_path):
    cases, crashes = fuzz.campaign(CASES, FIRST, tmp_path)
    text = fuzz.report(cases, crashes, limit=5)
    print(text)
    assert len(cases) == CASES
    accepted = sum(c.outcome == "accepted" for c in cases)
    fitted = sum(c.mutations[:1] == ["[read and fit]"] for c in cases)
    # the campaign is not trivial: it exercises both outcomes and the fits
    assert accepted >= CASES // 20 and fitted >= CASES // 100, text
    assert not crashes, text


@pytest.mark.slow
def test_every_rejection_names_where(tmp_path):
    """A rejected set's message names the manifest or the file, and a key, column, line or experiment."""
    base = fuzz.base_set()
    for seed in range(1, 200):
        c = fuzz.run_case(base, seed, tmp_path / "s")
        if c.outcome == "rejected":
            assert str(tmp_path) in c.message, (c.mutations, c.message)
            assert any(
                w in c.message
                for w in (
                    "key '",
                    "column '",
                    "line ",
                    "experiment",
                    "manifest",
                    "YAML",
                    "UTF-8",
                    "empty file",
                    "folder",
                    "does not exist",
                    "CSV",
                )
            ), (c.mutations, c.message)


# --- property-based: the reader ---------------------------------------------------------------------


def _write_set(folder, columns: dict[str, list], kind="motor-step", rig=None):
    folder.mkdir(parents=True, exist_ok=True)
    names = list(columns)
    n = max(len(v) for v in columns.values())
    lines = [",".join(names)]
    for i in range(n):
        lines.append(",".join(columns[k][i] if i < len(columns[k]) else "" for k in names))
    (folder / "d.csv").write_text("\n".join(lines) + "\n", encoding="utf-8", errors="surrogatepass")
    man = {
        "format": "steerid/1",
        "name": "h",
        "rig": rig or {"encoder_counts_per_rev": 4096},
        "experiments": [{"file": "d.csv", "kind": kind, "id": "e"}],
    }
    (folder / "manifest.yaml").write_text(fuzz.yaml_text(man))


NUMBER_TEXT = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(min_value=-(10**30), max_value=10**30).map(str),
    st.sampled_from(["nan", "inf", "-inf", "1e308", "1e-320", "", " ", "abc", "1,5", "0x1p3", "1e999", "+1", "-0"]),
)
HEADERS = st.sampled_from(
    [
        "time_s",
        "time_ms",
        "voltage_V",
        "position_counts",
        "position_rad",
        "position_deg",
        "speed_rpm",
        "position",
        "voltage_mV",
        "x_y",
        "time_h",
        "Time_s",
        " voltage_V",
    ]
)


@settings(max_examples=150 * SCALE, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    n=st.integers(2, 40),
    volts=st.floats(-30, 30, allow_nan=False),
    cpr=st.sampled_from([1, 500, 4096, 10**6]),
    bad=st.lists(st.tuples(st.integers(0, 40), st.integers(0, 2), NUMBER_TEXT), max_size=3),
    header=st.one_of(st.none(), st.tuples(st.integers(0, 2), HEADERS)),
)
def test_reader_takes_a_valid_file_and_nothing_it_cannot_stand_behind(tmp_path_factory, n, volts, cpr, bad, header):
    """A valid motor step always reads, as written; a corrupted one either reads to finite numbers with time
    increasing or gives steerid's error."""
    cols = {
        "time_s": [f"{i * 0.001:.6f}" for i in range(n)],
        "voltage_V": [repr(0.0 if i == 0 else volts) for i in range(n)],
        "position_counts": [str(i * i) for i in range(n)],
    }
    names = list(cols)
    for row, col, text in bad:
        if row < n:
            cols[names[col]][row] = text
    if header is not None:
        cols = {(header[1] if i == header[0] else k): v for i, (k, v) in enumerate(cols.items())}
    folder = tmp_path_factory.mktemp("h")
    _write_set(folder, cols, rig={"encoder_counts_per_rev": cpr})
    clean = not any(row < n for row, _, _ in bad) and header is None
    try:
        rset = read_set(folder)
    except InputError as exc:
        assert not clean, f"a valid file was refused: {exc}"
        assert str(exc).strip()
        return
    rec = rset.by_id("e")
    for q in ("time", "voltage", "position"):
        if rec.has(q):
            assert np.all(np.isfinite(rec[q])), q
    if rec.has("time"):
        assert np.all(np.diff(rec["time"]) > 0)
    if clean:
        assert np.allclose(rec["position"], np.arange(n) ** 2 * 2 * math.pi / cpr)
        assert rec["voltage"][-1] == volts


YAML_VALUES = st.recursive(
    st.one_of(
        st.none(),
        st.booleans(),
        st.integers(min_value=-(10**20), max_value=10**20),
        st.floats(allow_nan=True, allow_infinity=True),
        st.text(max_size=8),
    ),
    lambda inner: st.one_of(st.lists(inner, max_size=3), st.dictionaries(st.text(max_size=6), inner, max_size=3)),
    max_leaves=6,
)


def _paths(doc):
    return [path for path, _ in fuzz.leaves(doc)]


@settings(max_examples=200 * SCALE, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
@pytest.mark.slow
def test_manifest_values_of_any_type_give_steerid_errors(tmp_path_factory, data):
    folder = tmp_path_factory.mktemp("m")
    base = fuzz.base_set()
    for rel, b in base.items():
        p = folder / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(b)
    doc = parse(base["manifest.yaml"])
    path = data.draw(st.sampled_from(list(_paths(doc))))
    doc = fuzz.set_at(doc, path, data.draw(YAML_VALUES))
    (folder / "manifest.yaml").write_text(fuzz.yaml_text(doc, allow_unicode=True))
    try:
        read_set(folder)
    except SteeridError as exc:
        assert str(exc).strip()


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(fuzz.yaml_inputs()))
def test_yaml_inputs_with_values_of_any_type_give_steerid_errors(tmp_path_factory, name):
    text, reader = fuzz.yaml_inputs()[name]
    doc0 = parse(text)

    @settings(max_examples=60 * SCALE, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
    @given(data=st.data())
    def check(data):
        folder = tmp_path_factory.mktemp("y")
        doc = parse(fuzz.yaml_text(doc0))
        path = data.draw(st.sampled_from(list(_paths(doc))))
        doc = fuzz.set_at(doc, path, data.draw(YAML_VALUES))
        c = fuzz.run_yaml_case(name, fuzz.yaml_text(doc, allow_unicode=True).encode(), reader, 0, folder)
        assert c.outcome != "crash", c.message

    check()


@settings(max_examples=100 * SCALE, deadline=None)
@given(
    value=st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-(10**40), 10**40)),
    key=st.sampled_from(["K", "kg", "kt", "b", "Tcf", "tau", "Jm", "R"]),
)
@pytest.mark.slow
def test_a_model_file_holds_only_physical_numbers(tmp_path_factory, value, key):
    """A motor constant read from a file is finite, in range and of the right sign, or the reader says which key."""
    doc = parse((fuzz.ROOT / "tests" / "reference_outputs" / "example-model.yaml").read_text())
    doc["motor"][key]["value"] = value
    p = tmp_path_factory.mktemp("mod") / "model.yaml"
    p.write_text(fuzz.yaml_text(doc))
    try:
        m = read_model(p)
    except InputError as exc:
        assert "key" in str(exc)
        return
    for v in (m.motor.kt, m.motor.kg, m.motor.R, m.motor.Jm, m.motor.b, m.motor.Tcf):
        assert math.isfinite(v) and v >= 0
    assert m.motor.kt > 0 and m.motor.R > 0 and m.motor.Jm > 0


def test_friction_that_fits_to_nothing_reads_back(tmp_path):
    """fit-load may fit a friction term to 1e-20 (no friction there): the file it writes must read back
    (the scorecard's Stribeck and constant-load sets did, until a lower bound refused them); a constant that
    must be positive may not be that small."""
    doc = parse((fuzz.ROOT / "tests" / "reference_outputs" / "example-model.yaml").read_text())
    doc["load"]["b"]["value"], doc["load"]["Tc"]["value"], doc["motor"]["Tcf"]["value"] = 2.1e-20, 1.0e-18, 0.0
    p = tmp_path / "model.yaml"
    p.write_text(fuzz.yaml_text(doc))
    m = read_model(p)
    assert m.load.b == 2.1e-20 and m.load.Tc == 1e-18 and m.motor.Tcf == 0.0
    doc["motor"]["kt"]["value"] = 1e-20
    p.write_text(fuzz.yaml_text(doc))
    with pytest.raises(InputError, match="key 'kt': 1e-20 is outside any plausible rig"):
        read_model(p)


@pytest.mark.parametrize("index", range(len(fuzz.base_set_entries())))
def test_a_kind_changed_under_an_entry_gives_steerids_error_or_an_answer(tmp_path, index):
    """Every entry of the base set relabelled with every kind of the format (the family of the fuzzed
    torque-arm entry that became a motor-step): read and fit end in an answer or steerid's error, and no
    library warning but numpy's floating-point notes (which the CLI silences) is raised."""
    import warnings
    from steerid.core.recording import KINDS

    base = fuzz.base_set()
    doc = parse(base["manifest.yaml"])
    for kind in KINDS:
        files = dict(base)
        d = parse(base["manifest.yaml"])
        d["experiments"][index]["kind"] = kind
        files["manifest.yaml"] = fuzz.yaml_text(d, sort_keys=False).encode()
        folder = tmp_path / kind
        for rel, data in files.items():
            (folder / rel).parent.mkdir(parents=True, exist_ok=True)
            (folder / rel).write_bytes(data)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                fuzz._fit(read_set(folder))
            except SteeridError as exc:
                assert str(exc).strip()
        loud = [w for w in caught if not issubclass(w.category, RuntimeWarning)]
        assert not loud, (doc["experiments"][index]["id"], kind, [str(w.message) for w in loud])


def test_bounds_that_cross_are_steerids_no_answer():
    from steerid.core.lsq import fit
    from steerid.errors import NoAnswerError

    with pytest.raises(NoAnswerError, match=r"no range for tau\[step-1\]"):
        fit(lambda x: x - 1.0, [0.5, 0.5], ["w", "tau[step-1]"], ([0.0, 2.0], [1.0, 1.0]))
    with pytest.raises(NoAnswerError, match="no range for w"):
        fit(lambda x: x - 1.0, [0.5], ["w"], ([float("nan")], [1.0]))


def test_the_cli_silences_library_warnings_and_the_apis(monkeypatch):
    """Library notes say nothing to a user, and the API's SteeridWarnings are the lines a command prints
    itself ("steerid: warning: ..."; once: tests/test_notebook.py): the warnings module shows none."""
    import sys
    import warnings
    import steerid.cli as cli
    from steerid.errors import SteeridWarning

    seen = {}

    def fake_app():
        with warnings.catch_warnings(record=True) as caught:
            warnings.warn("a library's note", DeprecationWarning)
            warnings.warn("polyfit may be poorly conditioned", UserWarning)
            warnings.warn("steerid's own", SteeridWarning)
            seen["caught"] = [str(w.message) for w in caught]

    with warnings.catch_warnings():
        monkeypatch.setattr(cli, "app", fake_app)
        monkeypatch.setattr(sys, "argv", ["steerid", "fit-motor"])
        cli.main()
    assert seen["caught"] == []
