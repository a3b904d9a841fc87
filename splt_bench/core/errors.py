"""Error types. Each message is one line that names the culprit (file, field, value)."""


class SpltBenchError(Exception):
    """Base class: the CLI prints these as one line and exits non-zero."""


class SpecError(SpltBenchError):
    """A task spec file is missing, malformed or inconsistent."""


class UnknownTaskError(SpltBenchError):
    """A task id that no spec in tasks/ declares."""


class OptionsError(SpltBenchError, ValueError):
    """An unknown key or an out-of-range value in ``reset(options=...)``."""


class DatasetError(SpltBenchError):
    """A dataset folder that is corrupt, incomplete or of another version."""


class AgentSpecError(SpltBenchError):
    """An agent spec string that cannot be resolved to an agent."""


class ResultsError(SpltBenchError):
    """A results file that does not validate against the results schema."""
