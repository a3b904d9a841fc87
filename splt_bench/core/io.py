"""Atomic file writes and checksums."""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from splt_bench.core.errors import SpltBenchError


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_UMASK = _umask()


def sha256_file(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def sha256_bytes(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def atomic_write(path: Path, write: Callable[[Path], None]) -> None:
    """Call ``write(tmp)`` on a temp file beside ``path``, fsync it, then rename it over ``path``.

    A reader never sees a partial file: either the old one, or the complete new one.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        write(tmp)
        os.chmod(tmp, 0o666 & ~_UMASK)
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def atomic_write_bytes(path: Path, data: bytes) -> None:
    atomic_write(path, lambda tmp: tmp.write_bytes(data))


def dumps_json(obj: Any, compact: bool = False) -> str:
    """Canonical JSON: sorted keys, trailing newline; two-space indent unless ``compact``."""
    return json.dumps(obj, indent=None if compact else 2, sort_keys=True, allow_nan=False,
                      separators=(",", ":") if compact else None) + "\n"


def atomic_write_json(path: Path, obj: Any, compact: bool = False) -> None:
    atomic_write_bytes(path, dumps_json(obj, compact).encode())


def read_json(path: Path, what: str = "JSON file") -> Any:
    try:
        return json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise SpltBenchError(f"{path}: {what} not found") from None
    except json.JSONDecodeError as e:
        raise SpltBenchError(f"{path}: not valid JSON ({e.msg} at line {e.lineno})") from None


LOCK = ".lock"


@contextmanager
def exclusive(folder: Path, what: str) -> Iterator[None]:
    """Hold ``folder/.lock`` (an OS file lock, released when the process ends, however it ends)
    while writing ``folder``: a second process that would write the same folder at the same
    time gets one line instead of mixing its files into the first one's."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    try:
        import fcntl
    except ImportError:                     # pragma: no cover - not POSIX: no lock
        yield
        return
    with open(folder / LOCK, "a") as handle:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise SpltBenchError(f"{folder}: another process is writing this {what} now; wait "
                                 "for it to finish or choose another --out") from None
        yield
