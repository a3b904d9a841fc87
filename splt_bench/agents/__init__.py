"""Everything that turns something into an agent: built-ins, agent strings, checkpoints, and the
planners and policy wrappers of trained models (SPLT search, TT beam, context policies)."""
