"""``steerid next-experiment``: which experiment to record next, with the gain it is predicted to bring."""
