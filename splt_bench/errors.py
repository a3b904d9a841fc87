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


class AgentError(SpltBenchError):
    """An agent raised, returned an invalid action or exceeded its time limit."""


class SimulatorError(SpltBenchError):
    """The simulator of one episode died; ``slot`` is its index in the batch."""

    def __init__(self, message: str, slot: int) -> None:
        super().__init__(message)
        self.slot = slot


class ResultsError(SpltBenchError):
    """A results file that does not validate against the results schema."""
