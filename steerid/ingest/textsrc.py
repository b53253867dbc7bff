"""Text sources: CSV dialects (a units row, ``;`` with decimal commas, preamble lines, tabs) and
NI LabVIEW Measurement files (LVM)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from ..errors import InputError
from .channels import Channel, Source

DELIMITERS = (";", "\t", ",")
# a number as a row detector sees it (digits with any '.', ',' or "'" marks); _number then reads it under the
# file's marks and names the cell it cannot read, so a badly grouped number is an error, never a header
_NUM = re.compile(r"^[+-]?([\d.,']*\d[\d.,']*|[.,]\d+)([eE][+-]?\d+)?$|^[+-]?(nan|inf|infinity)$", re.IGNORECASE)
_GROUPED = {m: re.compile(r"^[+-]?\d{1,3}(" + re.escape(m) + r"\d{3})+([.,]\d*)?([eE][+-]?\d+)?$") for m in ".,'"}


MAX_TEXT_BYTES = 512 * 2**20  # a text source is parsed line by line in Python: about 10 times its size in memory


def _text(path: Path) -> str:
    size = path.stat().st_size
    if size > MAX_TEXT_BYTES:
        raise InputError(
            f"{path}: {size / 2**20:,.0f} MiB: steerid's CSV-dialect reader takes text files of up to "
            f"{MAX_TEXT_BYTES / 2**20:.0f} MiB (about 15 million rows of three columns); export the log "
            f"as Parquet, or as several files"
        )
    raw = path.read_bytes()
    for enc in ("utf-8-sig", "cp1252"):  # a DAQ on Windows writes its code page
        try:
            return raw.decode(enc)
        except UnicodeDecodeError:
            continue
    raise InputError(f"{path}: not a text file (neither UTF-8 nor Windows-1252)")


def _fields(line: str, d: str) -> list[str]:
    return [f.strip().strip('"').strip() for f in line.split(d)]


def _numeric(tok: str) -> bool:
    return bool(_NUM.match(tok))


def _dialect(lines: list[str], path: Path) -> tuple[str, int]:
    """(delimiter, fields per row): the delimiter that splits the most trailing rows alike into
    numeric fields (ties: more fields)."""
    best = None
    for d in DELIMITERS:
        n, run = None, 0
        for ln in reversed(lines[-200:]):
            f = _fields(ln, d)
            if len(f) < 2 or (n is not None and len(f) != n) or not all(_numeric(x) for x in f if x != ""):
                break
            n, run = len(f), run + 1
        if run and (best is None or (run, n) > (best[2], best[1])):
            best = (d, n, run)
    if best is None:
        raise InputError(
            f"{path}: cannot tell the CSV dialect: the last rows do not split into numbers on ';', tab or ','"
        )
    return best[0], best[1]


def _marks(rows: list[list[str]], d: str) -> tuple[str, str | None]:
    """(decimal mark, thousands separator) of the data rows. A number that holds both '.' and ',' says
    which is which (the last is the decimal mark); else a ',' in a file not separated by ',' is the
    decimal mark; an apostrophe only ever groups thousands."""
    both = [x for row in rows[:2000] for x in row if "." in x and "," in x]
    if both:
        last = max(both[0].rfind("."), both[0].rfind(","))
        decimal = both[0][last]
    else:
        decimal = "," if d != "," and any("," in x for row in rows[:50] for x in row) else "."
    other = "." if decimal == "," else ("," if d != "," else None)
    if any("'" in x for row in rows[:2000] for x in row):
        return decimal, "'"
    return decimal, other


def _number(tok: str, decimal: str, thousands: str | None, where: str) -> float:
    """A token as a float under the file's decimal mark and thousands separator; grouping that is not in
    threes is an error (it cannot be told from a decimal mark)."""
    if thousands and thousands in tok:
        if not _GROUPED[thousands].match(tok):
            raise InputError(
                f"{where}: {tok!r} is not a number under this file's marks (decimal '{decimal}', "
                f"thousands '{thousands}')"
            )
        tok = tok.replace(thousands, "")
    if decimal == ",":
        tok = tok.replace(",", ".")
    try:
        return float(tok)
    except ValueError:
        raise InputError(f"{where}: {tok!r} is not a number (decimal mark '{decimal}')") from None


def read_csv(path: Path) -> Source:
    """A bench's text export: its delimiter and header found, the numeric rows as channels."""
    lines = _text(path).splitlines()
    while lines and not lines[-1].strip():
        lines.pop()
    if not lines:
        raise InputError(f"{path}: the file is empty")
    d, nf = _dialect(lines, path)
    # data: the rows from the end upwards that split into nf numeric fields
    k = len(lines)
    while k > 0:
        f = _fields(lines[k - 1], d)
        if len(f) == nf and all(_numeric(x) for x in f if x != "") and any(x != "" for x in f):
            k -= 1
        else:
            break
    if k == len(lines):
        raise InputError(f"{path}: no numeric rows at the end of the file")
    if k == 0:
        raise InputError(f"{path}: no header row above the data")
    head = _fields(lines[k - 1], d)
    units: list[str] | None = None
    if k >= 2 and len(_fields(lines[k - 2], d)) == nf and not all(_numeric(x) for x in _fields(lines[k - 2], d)):
        units, head = head, _fields(lines[k - 2], d)  # a header row, then a row of units
    if len(head) != nf:
        raise InputError(f"{path}: the header row has {len(head)} fields, the data rows {nf}")
    rows = [_fields(ln, d) for ln in lines[k:]]
    decimal, thousands = _marks(rows, d)
    if len(set(head)) != len(head):
        raise InputError(f"{path}: column names repeat in the header: {head}")
    chans = {}
    for j, name in enumerate(head):
        col = []
        for r, row in enumerate(rows):
            tok = row[j]
            if tok == "":
                raise InputError(f"{path}: column '{name}', row {k + r + 1}: empty cell")
            col.append(_number(tok, decimal, thousands, f"{path}: column '{name}', row {k + r + 1}"))
        unit = units[j] if units else None
        chans[name] = Channel(name, np.array(col), unit or None, None, "rows")
    return Source(path, "csv", chans)


def read_lvm(path: Path) -> Source:
    """An LVM file: a file header and a channel header (``***End_of_Header***`` each), then a row of
    column names (``X_Value``, the channels, ``Comment``) and the data."""
    lines = _text(path).splitlines()
    if not lines or not lines[0].startswith("LabVIEW Measurement"):
        raise InputError(f"{path}: not an LVM file (its first line is not 'LabVIEW Measurement')")
    ends = [i for i, ln in enumerate(lines) if ln.strip().startswith("***End_of_Header***")]
    if len(ends) < 2:
        raise InputError(
            f"{path}: an LVM file needs a file header and a channel header, each ending in ***End_of_Header***"
        )
    head = {}
    for ln in lines[: ends[0]]:
        parts = ln.split("\t")
        if len(parts) >= 2:
            head[parts[0].strip()] = parts[1].strip()
    sep = {"Tab": "\t", "Comma": ",", "Semicolon": ";"}.get(head.get("Separator", "Tab"), "\t")
    decimal = head.get("Decimal_Separator", ".") or "."
    xcols = head.get("X_Columns", "One")
    chead = {}
    for ln in lines[ends[0] + 1 : ends[1]]:
        parts = ln.split(sep)
        if parts and parts[0].strip():
            chead[parts[0].strip()] = [p.strip() for p in parts[1:]]
    names_row = lines[ends[1] + 1].split(sep)
    data = [ln.split(sep) for ln in lines[ends[1] + 2 :] if ln.strip()]
    cols = [c.strip() for c in names_row]
    if cols and cols[-1] == "Comment":
        cols = cols[:-1]

    def num(tok: str, r: int, name: str) -> float:
        try:
            return float(tok.strip().replace(decimal, ".") if decimal != "." else tok)
        except ValueError:
            raise InputError(f"{path}: column '{name}', data row {r + 1}: not a number: {tok!r}") from None

    table = {j: np.array([num(row[j], r, cols[j]) for r, row in enumerate(data)]) for j in range(len(cols))}
    units = chead.get("Y_Unit_Label", [])
    x0, dx = chead.get("X0", []), chead.get("Delta_X", [])
    chans = {}
    ci = 0
    xt = None
    for j, name in enumerate(cols):
        if name == "X_Value":
            xt = table[j]
            continue
        if xcols == "No":
            t = float(x0[ci].replace(decimal, ".")) + np.arange(len(data)) * float(dx[ci].replace(decimal, "."))
            base = f"X0 + n Delta_X ({dx[ci]} s)"
        else:
            t, base = xt, "X_Value column"
        unit = units[ci] if ci < len(units) else None
        if name in chans:
            raise InputError(f"{path}: channel '{name}' appears twice")
        chans[name] = Channel(name, table[j], unit or None, t, base)
        ci += 1
    return Source(path, "lvm", chans)
