"""Bridges to the tools offline-RL researchers already use: Minari and d3rlpy.

Each module imports its library only when called, so the suite never needs them installed.
"""
