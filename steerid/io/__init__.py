"""All disk, YAML, CSV (pandas) and figure (matplotlib) work of steerid."""
