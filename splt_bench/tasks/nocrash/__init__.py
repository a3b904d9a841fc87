"""NoCrash-like urban driving in SUMO (libsumo): towns, one simulation, the batched task."""
