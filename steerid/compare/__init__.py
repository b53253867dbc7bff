"""``steerid compare``: a model's free run on a recording set, nothing refitted (MATLAB ``compare``)."""
