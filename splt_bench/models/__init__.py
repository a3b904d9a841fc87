"""Models on one shared GPT stack: SPLT (reference), and the baselines."""

# training settings that do not change the weights: ignored by resume checks and run grouping
RUNTIME_ONLY = ("checkpoint_every", "threads")
