"""Pure computations: units, recordings, signal processing, least squares, motor fits."""
