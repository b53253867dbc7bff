"""``steerid import`` declared: a recording set from the files a bench wrote, as an import map says."""

from __future__ import annotations

from ..result import StepSpec

SPEC = StepSpec(
    name="import",
    output="imported",
    help="A recording set from bench files (CSV, LVM, MAT, TDMS, MDF, Parquet) as an import map says.",
    batch=False,
)


def import_files(import_map, out):
    """Write the set the map ``import_map`` describes into ``out``: (the set's folder, the SimSet written)."""
    from .build import import_set

    return import_set(import_map, out)
