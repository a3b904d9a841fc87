"""The highway "leaderboard" task on highway-env: stochastic traffic, 8-sector observation."""
