"""Atomic file output shared by every vbi writer (NetCDF, CSV/Markdown, figures).

A file is written under a temporary name in its own directory and renamed onto its final name
only when complete (:func:`os.replace` is atomic on POSIX), so an interrupted writer never
leaves a partial file that a workflow could take for a result. The temporary name records the
writer's host and process id, ``.<name>.<host>.<pid>.<random>.tmp``: a writer killed outright
(SIGKILL, OOM killer) cannot remove its temporary, and :func:`remove_orphans` later deletes
exactly the temporaries whose writer is known to be gone (same host, process not running).
"""

from __future__ import annotations

import contextlib
import os
import re
import socket
import tempfile
from collections.abc import Iterator
from pathlib import Path

_ORPHAN = re.compile(r"^\..+\.(?P<host>[^.]+)\.(?P<pid>\d+)\.[^.]+\.tmp$")


def _host() -> str:
    return socket.gethostname().replace(".", "-") or "localhost"


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it onto ``path`` if the block succeeds,
    delete it if the block raises (including KeyboardInterrupt)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.{_host()}.{os.getpid()}.", suffix=".tmp",
                               dir=path.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # exists, owned by someone else
        return True
    return True


def remove_orphans(root: str | os.PathLike) -> list[Path]:
    """Delete the temporaries under ``root`` left by writers of this host that no longer run;
    return them. Temporaries of running writers, or of other hosts (a shared file system on a
    cluster), are left alone."""
    removed = []
    host = _host()
    for p in Path(root).rglob(".*.tmp"):
        m = _ORPHAN.match(p.name)
        if m and m["host"] == host and not _alive(int(m["pid"])):
            p.unlink(missing_ok=True)
            removed.append(p)
    return removed
