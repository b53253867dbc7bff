"""``steerid batch``: every recording set below a folder through the pipeline, checked against tolerances."""
