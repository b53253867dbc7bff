"""The repository a newcomer reads: every public function documented, the README's layout true to
the tree, no reference to anything outside the repository, test modules that import only helpers."""

import ast
import importlib
import inspect
import pkgutil
import posixpath
import re
import subprocess

import steerid
from support import ROOT


def _public_objects():
    for m in pkgutil.walk_packages(steerid.__path__, "steerid."):
        if m.name.rsplit(".", 1)[-1].startswith("_"):
            continue
        mod = importlib.import_module(m.name)
        for name, obj in vars(mod).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != mod.__name__:
                continue
            if inspect.isfunction(obj) or inspect.isclass(obj):
                yield f"{m.name}.{name}", obj, obj.__doc__ if inspect.isclass(obj) else inspect.getdoc(obj)
            if inspect.isclass(obj):
                for an, a in vars(obj).items():
                    f = a.fget if isinstance(a, property) else getattr(a, "__func__", a)
                    if not an.startswith("_") and inspect.isfunction(f):
                        yield (
                            f"{m.name}.{name}.{an}",
                            f,
                            inspect.getdoc(a if isinstance(a, property) else getattr(obj, an)),
                        )


def test_every_public_function_class_and_method_has_a_docstring():
    missing = [q for q, _, doc in _public_objects() if not doc]
    assert not missing, f"{len(missing)} without a docstring: " + ", ".join(missing[:20])


def test_the_api_functions_have_numpydoc_sections():
    import steerid.api as api

    for name in steerid.__all__ if hasattr(steerid, "__all__") else dir(api):
        f = getattr(api, name, None)
        if not inspect.isfunction(f) or f.__module__ != "steerid.api" or name.startswith("_"):
            continue
        doc = inspect.getdoc(f)
        for section in ("Parameters", "Returns", "Examples"):
            assert re.search(rf"^{section}\n-+$", doc, re.M), f"steerid.{name}: no {section} section"


def _tracked(*patterns):
    out = subprocess.run(["git", "ls-files", *patterns], cwd=ROOT, capture_output=True, text=True).stdout.split()
    return [ROOT / p for p in out if (ROOT / p).is_file()]


def test_nothing_refers_to_files_outside_the_repository_or_to_the_projects_history():
    """No file names what a user of the repository cannot open (another folder's documents, an issue number) or
    speaks of how the project was worked on rather than of the project: a numbered work period ("session 12"),
    "the issue", "the brief", an undefined "contract". Dates say when a figure was measured."""
    outside = re.compile(
        r"\.\./shared|cli-contract\.md|recordings-format\.md|model-effects\.md|"
        r"bench-calibration\.md|import-mapping\.md|\bissue #?\d+|\bissues \d+|"
        r"\bsession \d+|\bthe issue\b|\bthe brief\b|\bcontracts?\b",
        re.I,
    )
    lines, first = inspect.getsourcelines(
        test_nothing_refers_to_files_outside_the_repository_or_to_the_projects_history
    )
    own = range(first, first + len(lines))  # (this test's own words and pattern)
    hits = []
    for f in _tracked("*.py", "*.md", "*.yaml", "*.toml", "Makefile", ".ci/run"):
        if "reference_outputs" in f.parts:
            continue
        mine = f.name == "test_repository.py"
        for i, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
            if outside.search(line) and not (mine and i in own):
                hits.append(f"{f.relative_to(ROOT)}:{i}: {line.strip()[:80]}")
    assert not hits, "\n".join(hits[:20])


def test_the_readme_layout_table_names_every_package_and_only_what_exists():
    text = (ROOT / "README.md").read_text()
    table = text[text.index("## Layout") : text.index("## Documentation")]
    named: set[str] = set()
    for row in re.findall(r"^\| (.*?) \|", table, re.M):
        base = ""
        for item in re.findall(r"`([^`]+)`", row):
            if "/" in item.rstrip("/"):  # a path from the root; the items after it are its siblings
                path = item
                base = posixpath.dirname(item.rstrip("/")) + "/"
            else:
                path = base + item
            named.add(path.rstrip("/"))
            assert (ROOT / path).exists(), f"README's layout names {path}, which is not in the tree"
    pkg = ROOT / "steerid"
    packages = {f"steerid/{p.name}" for p in pkg.iterdir() if (p / "__init__.py").exists()}
    modules = {f"steerid/{p.name}" for p in pkg.glob("*.py") if p.name != "__init__.py"}
    missing = sorted((packages | modules) - named)
    assert not missing, f"README's layout table does not name {missing}"


def test_test_modules_import_helpers_not_other_test_modules():
    bad = []
    for f in sorted((ROOT / "tests").glob("test_*.py")):
        for node in ast.walk(ast.parse(f.read_text())):
            names = (
                [a.name for a in node.names]
                if isinstance(node, ast.Import)
                else [node.module or ""]
                if isinstance(node, ast.ImportFrom)
                else []
            )
            bad += [f"{f.name} imports {n}" for n in names if n.split(".")[0].startswith(("test_", "conftest"))]
    assert not bad, bad


def test_a_step_is_declared_once_in_its_package_and_read_from_there():
    """Each step's StepSpec lives in its package's command.py; STEPS (the CLI, batch, the demo) holds those
    very objects; every CLI command but batch is a step; a Result carries its step's answer keys."""
    from typer.main import get_command

    from steerid.batch.config import BATCH_STEPS
    from steerid.cli import app
    from steerid.result import StepSpec
    from steerid.steps import STEPS

    declared = {}
    for f in sorted((ROOT / "steerid").glob("*/command.py")):
        mod = importlib.import_module(f"steerid.{f.parent.name}.command")
        assert isinstance(mod.SPEC, StepSpec), f
        declared[mod.SPEC.name] = mod.SPEC
    assert {n: s.spec for n, s in STEPS.items()} == declared
    assert all(STEPS[n].spec is declared[n] for n in declared)
    commands = set(get_command(app).commands) - {"batch"}
    assert commands == set(STEPS), commands ^ set(STEPS)
    assert set(BATCH_STEPS) == {n for n, s in declared.items() if s.batch}
    res = steerid.fit_motor(ROOT / "recordings" / "example")
    assert res.answer_keys == declared["fit-motor"].answer_keys and "motor.kt" in res.answer_keys


def test_every_public_class_has_its_own_docstring_and_the_results_an_attributes_section():
    """A dataclass's generated signature is no documentation: the source must say what the class is; each
    step's result (the ``value`` of its Result) lists every field in an Attributes section, as scipy's
    OptimizeResult does."""
    import dataclasses

    bare = []
    for f in sorted((ROOT / "steerid").rglob("*.py")):
        for node in ast.parse(f.read_text()).body:
            if isinstance(node, ast.ClassDef) and not node.name.startswith("_") and not ast.get_docstring(node):
                bare.append(f"{f.relative_to(ROOT)}:{node.name}")
    assert not bare, bare
    from steerid.bench.calibrate import BenchResult
    from steerid.compare.run import Comparison
    from steerid.diagnosis.result import Diagnosis
    from steerid.load.fit import LoadFit
    from steerid.motor.fit import MotorFit
    from steerid.nextexp.search import NextPlan
    from steerid.tune.search import Tuning

    for cls in (MotorFit, LoadFit, Diagnosis, Tuning, BenchResult, Comparison, NextPlan):
        doc = inspect.getdoc(cls)
        assert re.search(r"^Attributes\n-+$", doc, re.M), cls.__name__
        section = doc[doc.index("Attributes") :]
        listed = set(re.findall(r"^(\w+)(?:, \w+)*\s*:", section, re.M)) | {
            n.strip() for line in re.findall(r"^([\w, ]+) :", section, re.M) for n in line.split(",")
        }
        missing = [f.name for f in dataclasses.fields(cls) if f.name not in listed]
        assert not missing, (cls.__name__, missing)


def test_every_file_with_numba_kernels_is_watched_by_the_cache_guard(tmp_path):
    """numba keys a cached kernel by its own file only, so a caller keeps an edited callee's old code
    (steerid/jitcache.py): every file that imports numba is among the guard's sources, and an edit of one
    empties the caches and rewrites the stamp."""
    from steerid import jitcache

    watched = set(jitcache.sources())
    with_numba = {
        p.resolve()
        for p in (ROOT / "steerid").rglob("*.py")
        if "from numba import" in p.read_text() or "import numba" in p.read_text()
    }
    assert with_numba and with_numba <= watched, sorted(str(p) for p in with_numba - watched)
    # the guard on a copy of the package's layout: an edited source drops the caches beside it
    import shutil

    root = tmp_path / "pkg"
    shutil.copytree(ROOT / "steerid" / "models", root / "models", ignore=shutil.ignore_patterns("__pycache__"))
    cache = root / "models" / "__pycache__"
    cache.mkdir()
    (cache / "kernel.advance-1.py311.nbi").write_text("")
    (cache / "kernel.advance-1.py311.1.nbc").write_text("")
    old_root, old_stamp = jitcache.ROOT, jitcache.STAMP
    try:
        jitcache.ROOT, jitcache.STAMP = root, root / "__pycache__" / "numba-sources.stamp"
        assert jitcache.check() and not list(cache.glob("*.nb*"))  # no stamp yet: dropped, stamp written
        (cache / "kernel.advance-1.py311.nbi").write_text("")
        assert not jitcache.check() and list(cache.glob("*.nbi"))  # nothing changed: kept
        src = root / "models" / "link.py"
        src.write_text(src.read_text() + "\n# edited\n")
        assert jitcache.check() and not list(cache.glob("*.nb*"))  # an edit: dropped
    finally:
        jitcache.ROOT, jitcache.STAMP = old_root, old_stamp
