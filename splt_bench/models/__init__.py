"""Models on one shared GPT stack: SPLT (reference), and the baselines."""
