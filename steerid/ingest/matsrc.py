"""MATLAB sources: MAT v5 (scipy) and MAT v7.3 (HDF5, h5py), one naming for both.

A channel is a variable path: ``voltage``, ``data.voltage``, ``X(1).Data`` (1-based indices of
struct arrays). Two "structures with time" are read as signals by name with their time base:
Simulink's (fields ``time`` and ``signals``, each signal with ``values`` and ``label``):
``S.<label>``; and dSPACE ControlDesk's (fields ``X``, the time in ``X(1).Data``, and ``Y``, a
struct array with ``Name`` and ``Data``): ``S.Y.<Name>``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputError
from .channels import Channel, Source, as_vector, need


class _Tree:
    """Collects channels and the variable tree while walking a MAT file."""

    def __init__(self, path: Path):
        self.path = path
        self.chans: dict[str, Channel] = {}
        self.lines: list[str] = []

    def leaf(self, name: str, value, depth: int, time=None, base: str = "rows") -> None:
        a = np.asarray(value)
        if a.ndim == 2 and min(a.shape) > 1 and a.dtype.kind in "biuf":
            self._matrix(name, a, depth)
            return
        try:
            v = as_vector(value, f"{self.path}: variable '{name}'")
        except InputError:
            self.lines.append("  " * depth + f"{name}  {np.shape(value)} (not a numeric vector)")
            return
        self.chans[name] = Channel(name, v, None, time, base)
        self.lines.append("  " * depth + f"{name}  [{len(v)}]" + (f"  time base: {base}" if time is not None else ""))

    def _matrix(self, name: str, a: np.ndarray, depth: int) -> None:
        """A matrix of signals (``data = [t u y]``): its columns as ``name(:,j)`` (MATLAB's 1-based
        indices), and its rows as ``name(i,:)`` where it is wider than tall (signals stored as rows)."""
        rows, cols = a.shape
        self.lines.append(
            "  " * depth
            + f"{name}  matrix {rows} x {cols}: columns {name}(:,1) .. {name}(:,{cols})"
            + (f", rows {name}(1,:) .. {name}({rows},:)" if cols > rows else "")
        )
        for j in range(cols):
            self.chans[f"{name}(:,{j + 1})"] = Channel(
                f"{name}(:,{j + 1})", as_vector(a[:, j], name), None, None, "rows"
            )
        if cols > rows:
            for i in range(rows):
                self.chans[f"{name}({i + 1},:)"] = Channel(
                    f"{name}({i + 1},:)", as_vector(a[i, :], name), None, None, "rows"
                )


def _signals_with_time(tree: _Tree, name: str, get, depth: int) -> bool:
    """Read a Simulink or dSPACE structure with time at ``name``; ``get(field)`` gives a field's value or
    list of struct-array elements (each a dict-like ``get``). True when it was one."""
    fields = get(None)
    if {"time", "signals"} <= fields:
        t = as_vector(get("time"), f"{tree.path}: '{name}.time'")
        tree.lines.append("  " * depth + f"{name}  Simulink structure with time [{len(t)}]")
        for sig in get("signals", elements=True):
            label = sig("label") if "label" in sig(None) else sig("blockName")
            label = str(label).strip() if label is not None else ""
            if not label:
                continue
            tree.leaf(f"{name}.{label}", sig("values"), depth + 1, t, f"{name}.time")
        return True
    if {"X", "Y"} <= fields:
        xs = get("X", elements=True)
        if not xs or "Data" not in xs[0](None):
            return False
        t = as_vector(xs[0]("Data"), f"{tree.path}: '{name}.X(1).Data'")
        tree.lines.append("  " * depth + f"{name}  dSPACE structure with time [{len(t)}]")
        for sig in get("Y", elements=True):
            if "Name" not in sig(None) or "Data" not in sig(None):
                continue
            tree.leaf(f"{name}.Y.{str(sig('Name')).strip()}", sig("Data"), depth + 1, t, f"{name}.X(1).Data")
        return True
    return False


# ---- MAT v5 (scipy) -------------------------------------------------------------------------


def _v5_get(obj):
    def get(field, elements=False):
        if field is None:
            return set(getattr(obj, "_fieldnames", ()))
        v = getattr(obj, field)
        if elements:
            items = list(np.atleast_1d(v)) if isinstance(v, np.ndarray) and v.dtype == object else [v]
            return [_v5_get(e) for e in items]
        return v

    return get


def _v5_walk(tree: _Tree, name: str, v, depth: int) -> None:
    from scipy.io.matlab import mat_struct

    if isinstance(v, mat_struct):
        if _signals_with_time(tree, name, _v5_get(v), depth):
            return
        tree.lines.append("  " * depth + f"{name}  struct")
        for f in v._fieldnames:
            _v5_walk(tree, f"{name}.{f}", getattr(v, f), depth + 1)
    elif isinstance(v, np.ndarray) and v.dtype == object:
        tree.lines.append("  " * depth + f"{name}  struct array [{v.size}]")
        for k, e in enumerate(v.ravel(order="F")):
            _v5_walk(tree, f"{name}({k + 1})", e, depth + 1)
    elif isinstance(v, str):
        tree.lines.append("  " * depth + f"{name}  '{v[:40]}'")
    else:
        tree.leaf(name, v, depth)


def read_mat(path: Path) -> Source:
    """A MAT file's channels (v4 to v7 by scipy, v7.3 by h5py)."""
    with open(path, "rb") as fh:
        head = fh.read(128)
    if b"MATLAB 7.3" in head or _is_hdf5(path):
        return read_mat73(path)
    from scipy.io import loadmat

    try:
        doc = loadmat(path, squeeze_me=True, struct_as_record=False, chars_as_strings=True)
    except (ValueError, TypeError, OSError, NotImplementedError) as exc:
        raise InputError(f"{path}: cannot read the MAT file: {exc}") from None
    tree = _Tree(path)
    for k, v in doc.items():
        if not k.startswith("__"):
            _v5_walk(tree, k, v, 0)
    return Source(path, "mat (v5)", tree.chans, tuple(tree.lines))


# ---- MAT v7.3 (HDF5) ------------------------------------------------------------------------


def _is_hdf5(path: Path) -> bool:
    with open(path, "rb") as fh:
        for off in (0, 512, 1024, 2048):
            fh.seek(off)
            if fh.read(8) == b"\x89HDF\r\n\x1a\n":
                return True
    return False


def _h5_value(f, obj):
    """A dataset's value as MATLAB means it: chars as a string, references dereferenced."""
    import h5py

    if isinstance(obj, h5py.Group):
        return obj
    cls = obj.attrs.get("MATLAB_class", b"")
    cls = cls.decode() if isinstance(cls, bytes) else str(cls)
    data = obj[()]
    if obj.dtype == h5py.ref_dtype:
        return [f[r] for r in np.asarray(data).ravel()]
    if cls == "char":
        return "".join(chr(c) for c in np.asarray(data).ravel())
    return np.asarray(data).T  # MATLAB stores column-major


def _h5_elements(f, node) -> list:
    """Getters of the elements of the struct (array) stored in group ``node``: a struct array keeps
    each field as a dataset of references, one per element."""
    import h5py

    fields = [k for k in node.keys() if not k.startswith("#")]
    first = node[fields[0]] if fields else None
    if isinstance(first, h5py.Dataset) and first.dtype == h5py.ref_dtype:
        return [_h5_get(f, node, k) for k in range(first.size)]
    return [_h5_get(f, node)]


def _h5_get(f, node, index=None):
    """``get`` of a struct (a group), or of element ``index`` of a struct array."""
    import h5py

    def raw(field):
        ds = node[field]
        if index is not None and isinstance(ds, h5py.Dataset) and ds.dtype == h5py.ref_dtype:
            return f[np.asarray(ds[()]).ravel()[index]]
        return ds

    def get(field, elements=False):
        if field is None:
            return {k for k in node.keys() if not k.startswith("#")}
        target = raw(field)
        if elements:
            return _h5_elements(f, target) if isinstance(target, h5py.Group) else []
        return target if isinstance(target, h5py.Group) else _h5_value(f, target)

    return get


def _h5_walk(f, tree: _Tree, name: str, obj, depth: int) -> None:
    import h5py

    if isinstance(obj, h5py.Group):
        if _signals_with_time(tree, name, _h5_get(f, obj), depth):
            return
        tree.lines.append("  " * depth + f"{name}  struct")
        for k in obj.keys():
            if not k.startswith("#"):
                _h5_walk(f, tree, f"{name}.{k}", obj[k], depth + 1)
        return
    v = _h5_value(f, obj)
    if isinstance(v, list):
        tree.lines.append("  " * depth + f"{name}  cell or struct array [{len(v)}]")
        for k, e in enumerate(v):
            _h5_walk(f, tree, f"{name}({k + 1})", e, depth + 1)
    elif isinstance(v, str):
        tree.lines.append("  " * depth + f"{name}  '{v[:40]}'")
    else:
        tree.leaf(name, v, depth)


def read_mat73(path: Path) -> Source:
    """A MAT v7.3 (HDF5) file's channels."""
    h5py = need("h5py", path, "a MAT v7.3 file")
    tree = _Tree(path)
    try:
        with h5py.File(path, "r") as f:
            for k in f.keys():
                if not k.startswith("#"):
                    _h5_walk(f, tree, k, f[k], 0)
    except OSError as exc:
        raise InputError(f"{path}: cannot read the MAT v7.3 (HDF5) file: {exc}") from None
    return Source(path, "mat (v7.3)", tree.chans, tuple(tree.lines))
