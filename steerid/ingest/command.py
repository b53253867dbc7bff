"""``steerid import`` declared: a recording set from the files a bench wrote, as an import map says."""

from __future__ import annotations

from ..result import StepOption, StepSpec, set_argument

SPEC = StepSpec(
    name="import",
    output="imported",
    help="A recording set from bench files (CSV, LVM, MAT, TDMS, MDF, Parquet) as an import map says.",
    batch=False,
    options=(
        StepOption(
            "list_file",
            "--list",
            "flag",
            False,
            "Print what the source file holds (channels as a map names them, unit, samples, rate, time base, "
            "first and last time) and exit.",
            batch=False,
        ),
    ),
    reads=(set_argument("MAP_OR_FILE", "The import map (MAP.yaml), or with --list a source file.", "target"),),
    out_help="Folder to write the recording set into (replaced whole).",
    out_option="optional",
    description=(
        "Turn the files a bench wrote (CSV dialects, LVM, MAT v5/v7.3, TDMS, MDF 3/4, Parquet) into a\n"
        "recording set, as an import map says (docs/recordings.md).\n"
        "\n"
        "Examples:  steerid import --list raw/run3.tdms\n"
        "           steerid import map.yaml -o recordings/gcart-2026-03-10 --report figures/import"
    ),
)


def import_files(import_map, out):
    """Write the set the map ``import_map`` describes into ``out``: (the set's folder, the SimSet written)."""
    from .build import import_set

    return import_set(import_map, out)
