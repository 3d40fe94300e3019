"""A training run's report: metrics table, learning curves and BEV frames of the model's outputs."""
