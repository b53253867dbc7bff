"""``steerid import``: recording sets from the files benches really write (docs/recordings.md).

- :mod:`.channels`: what a source holds (channels, units, time bases) and the optional readers;
- :mod:`.textsrc`, :mod:`.matsrc`, :mod:`.binsrc`: CSV dialects and LVM; MAT v5 and v7.3; TDMS,
  MDF 3/4 and Parquet; :mod:`.sources` picks one by suffix;
- :mod:`.mapping`: the import map; :mod:`.build`: the set, written as ``steerid simulate`` writes;
- :mod:`.listing`: ``steerid import --list``.
"""
