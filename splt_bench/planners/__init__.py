"""Test-time planners that turn trained models into agents."""
