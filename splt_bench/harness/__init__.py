"""The scoring harness: agents, metrics, scoring runs, results files and leaderboards."""
