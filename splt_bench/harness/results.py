"""Results files: one JSON per scored run, validated against ``results.schema.json``."""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path
from typing import Any

import jsonschema

from splt_bench.errors import ResultsError, SpltBenchError
from splt_bench.io import read_json

SCHEMA_VERSION = "1.0"


@cache
def results_schema() -> dict[str, Any]:
    return json.loads((Path(__file__).parent / "results.schema.json").read_text())


def validate(results: dict[str, Any], where: str) -> None:
    validator = jsonschema.Draft202012Validator(results_schema())
    error = next(iter(sorted(validator.iter_errors(results), key=lambda e: list(e.path))), None)
    if error is not None:
        field = ".".join(str(p) for p in error.absolute_path) or "(top level)"
        raise ResultsError(f"{where}: invalid results file: field '{field}': {error.message}")


def load_results(path: Path) -> dict[str, Any]:
    try:
        results = read_json(path, "results file")
    except SpltBenchError as e:
        raise ResultsError(str(e)) from None
    validate(results, str(path))
    return results
