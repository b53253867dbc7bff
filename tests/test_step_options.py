"""Each step's options are declared once (result.StepOption in the step's SPEC): the command line's flags, batch.yaml's
keys and the API's keywords are built from that declaration and reject the same bad values."""

import inspect
from pathlib import Path

import pytest
import typer

import steerid
from steerid.batch.config import OPTIONS, parse_batch_config
from steerid.cli import app
from steerid.errors import InputError
from steerid.steps import STEPS, chained_inputs, command_line
from support import EXAMPLE
from support.commands import cli

DECLARED = [(name, o) for name, step in STEPS.items() for o in step.spec.options]


def _command(name: str):
    return typer.main.get_command(app).commands[name]


@pytest.mark.parametrize("step,option", DECLARED, ids=[f"{n}:{o.name}" for n, o in DECLARED])
def test_the_command_line_option_is_the_declared_one(step, option):
    params = {p.name: p for p in _command(step).params}
    p = params[option.name]
    assert option.flag in p.opts and p.help == option.help
    if option.kind in ("int", "float"):
        assert p.default == option.default
        if option.low is not None:
            assert p.min == option.low and p.max == option.high


def test_batch_takes_every_declared_batch_option_and_no_other():
    for name, keys in OPTIONS.items():
        assert set(keys) == {o.name for o in STEPS[name].spec.options if o.batch}, name


@pytest.mark.parametrize(
    "step,key,bad",
    [("diagnose", "max_effects", 5), ("diagnose", "max_effects", True), ("calibrate-bench", "pvc_threshold", 0.95)],
)
def test_a_bad_value_is_refused_alike_by_batch_and_the_api(step, key, bad):
    with pytest.raises(InputError, match=f"options.{step}.{key}"):
        parse_batch_config({"options": {step: {key: bad}}}, None)
    call = {
        "diagnose": lambda: steerid.diagnose(EXAMPLE, "configs/example-model.yaml", max_effects=bad),
        "calibrate-bench": lambda: steerid.calibrate_bench("recordings/bench-example", pvc_threshold=bad),
    }[step]
    with pytest.raises(InputError, match=key):
        call()


def test_the_command_line_refuses_a_budget_or_horizon_that_is_not_positive():
    for args in (
        ["next-experiment", EXAMPLE, "--model", "configs/example-model.yaml", "--budget-s", "0"],
        ["compare", EXAMPLE, "--model", "configs/example-model.yaml", "--horizon-s", "-1"],
    ):
        p = cli(*args)
        assert p.returncode == 2 and "greater than 0" in p.stderr, p.stderr


def test_the_computations_defaults_are_the_declared_ones():
    """The functions below the steps keep a default of their own (tests call them directly): the declared one."""
    from steerid.bench.calibrate import calibrate
    from steerid.diagnosis.run import diagnose
    from steerid.nextexp.search import next_experiment

    def default(fn, name):
        return inspect.signature(fn).parameters[name].default

    assert default(diagnose, "max_effects") == STEPS["diagnose"].spec.default("max_effects")
    assert default(calibrate, "pvc_threshold") == STEPS["calibrate-bench"].spec.default("pvc_threshold")
    assert default(next_experiment, "budget_s") == STEPS["next-experiment"].spec.default("budget_s")
    assert default(steerid.diagnose, "max_effects") == STEPS["diagnose"].spec.default("max_effects")


def test_batch_chains_the_steps_by_their_declared_inputs(tmp_path):
    """batch's worker takes a step's input from the first of its declared source steps that ran: its output where
    it answered (or gave a no answer the input accepts), else the batch option of the same name, else the step is
    skipped saying why; a set without the kinds that need the input runs the step without it."""
    from steerid.batch.worker import _input

    motor = STEPS["fit-load"].spec.inputs[0]
    model_d, model_t = STEPS["diagnose"].spec.inputs[0], STEPS["tune-pid"].spec.inputs[0]
    ok, failed, no = {"status": "ok"}, {"status": "failed"}, {"status": "no answer"}
    volts = {"open-loop-step"}
    assert _input(motor, {"fit-motor": ok}, {}, volts, tmp_path) == (tmp_path / "motor.yaml", None)
    assert _input(motor, {"fit-motor": failed}, {"motor": "m.yaml"}, volts, tmp_path)[0].name == "m.yaml"
    assert _input(motor, {"fit-motor": failed}, {}, volts, tmp_path) == (None, "no motor: fit-motor failed")
    assert _input(motor, {}, {}, {"effort-log"}, tmp_path) == (None, None)  # effort logs need no motor file
    assert "no step writing it (fit-motor) ran" in _input(motor, {}, {}, volts, tmp_path)[1]
    assert _input(model_d, {"fit-load": no}, {}, volts, tmp_path)[0].name == "model.yaml"  # diagnose names the lack
    assert _input(model_t, {"fit-load": no}, {}, volts, tmp_path) == (None, "no model: fit-load no answer")
    assert _input(model_t, {"diagnose": ok, "fit-load": ok}, {}, volts, tmp_path)[0].name == "diagnosis.yaml"
    assert _input(model_t, {"diagnose": no, "fit-load": ok}, {}, volts, tmp_path) == (
        None,
        "no model: diagnose no answer",
    )


def test_batchs_summary_shows_what_a_no_answer_found(tmp_path):
    """A diagnosis that is no answer (partly explained, exit 1) is written: summary.md's diagnose table shows its
    cause and what is left, where it showed dashes."""
    from steerid.batch.summary import summary_md

    (tmp_path / "emps").mkdir()
    (tmp_path / "emps" / "diagnosis.yaml").write_text(
        "diagnosis:\n  cause: asymmetric-viscous\n  adequate: false\n  explained: partly\n"
        "  gain: {improvement_pct: 70.2}\n  remaining: {floors: 140.0}\n"
    )
    step = {"step": "diagnose", "status": "no answer", "figures": []}
    summary = {
        "out": str(tmp_path),
        "counts": {"pass": 1, "fail": 0, "broken": 0},
        "steerid": "0",
        "root": "r",
        "engine": "local",
        "cached": 0,
        "sets": [{"name": "emps", "status": "pass", "cached": False, "checks": [], "result": {"steps": [step]}}],
    }
    row = next(line for line in summary_md(summary).splitlines() if line.startswith("| emps | no answer"))
    assert "asymmetric-viscous" in row and "partly" in row and "140" in row and "70.2" in row, row


def _sample(o):
    """A value of declared option ``o`` (and how the command line's parser gives it back)."""
    if o.kind in ("int", "float"):
        v = o.default if o.default is not None else (o.low if o.low is not None else 1)
        return v, v
    return {
        "path": (Path("some/file.yaml"), Path("some/file.yaml")),
        "ids": (("a", "b"), "a,b"),
        "str": ("tcp://host:8786", "tcp://host:8786"),
        "flag": (True, True),
    }[o.kind]


@pytest.mark.parametrize("name", list(STEPS))
def test_every_step_command_is_built_from_its_declaration(name):
    """The command's arguments, -o and help are the declaration's; steps.command_line spells a call the command
    parses back to the values given."""
    spec = STEPS[name].spec
    cmd = _command(name)
    params = {p.name: p for p in cmd.params}
    assert cmd.help == spec.description and "steerid " + name in spec.description
    for o in spec.reads:
        p = params[o.name]
        assert p.required == o.required and p.help == o.help
        assert (o.flag in p.opts) if o.flag else (p.param_type_name == "argument" and p.metavar == o.metavar)
    out = params["out"]
    assert out.help == spec.out_help and out.required == (spec.out_option == "required")
    assert out.default == (Path(spec.output) if spec.out_option == "default" else None)
    given = {o.name: _sample(o) for o in spec.reads + spec.options}
    args = command_line(name, Path("o.yaml"), Path("figs"), **{k: v for k, (v, _) in given.items()})
    ctx = cmd.make_context(name, args[1:])
    for k, (_, parsed) in given.items():
        assert ctx.params[k] == parsed, k
    assert ctx.params["out"] == Path("o.yaml") and ctx.params["report"] == Path("figs") and ctx.params["quiet"]


def test_command_line_refuses_what_the_step_does_not_take_and_needs():
    with pytest.raises(TypeError, match="takes no budget_s"):
        command_line("diagnose", Path("d.yaml"), set_path="s", model="m", budget_s=3)
    with pytest.raises(TypeError, match="needs model"):
        command_line("diagnose", Path("d.yaml"), set_path="s")
    assert chained_inputs("diagnose", {"fit-load": Path("m.yaml")}) == {"model": Path("m.yaml")}
    assert chained_inputs("tune-pid", {"fit-load": Path("m.yaml"), "diagnose": Path("d.yaml")}) == {
        "model": Path("d.yaml")
    }
