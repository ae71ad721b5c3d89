"""The per-user cache: what fxc makes once and keeps between runs (the parser's table, the code of
its dataclasses' methods).

Files are marshal data under `$XDG_CACHE_HOME/fxc` (or `%LOCALAPPDATA%\\fxc`, or `~/.cache/fxc`).
The cache is an optimisation only: a missing, stale or unreadable file reads as nothing, and a
file that cannot be written is no error.  A file is replaced whole (written beside, then renamed),
so processes running at once never read half of one.
"""

from __future__ import annotations

import marshal
import os
from pathlib import Path


def cache_file(name: str) -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.environ.get("LOCALAPPDATA") \
        or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "fxc" / name


def load(path: Path):
    """The file's data, or None where it is missing, not marshal data, or not private to this user.

    A cache file holds code objects (fxc.dataclass_cache), so it is trusted as Python trusts its
    own bytecode caches, and a little less: on POSIX a file (or its directory) that another user
    owns or may write is not read."""
    try:
        if hasattr(os, "getuid"):
            for p in (path, path.parent):
                st = p.stat()
                if st.st_uid != os.getuid() or st.st_mode & 0o022:
                    return None
        data = path.read_bytes()
        return marshal.loads(data)
    except (OSError, ValueError, EOFError, TypeError):
        return None


def store(path: Path, data) -> None:
    try:
        path.parent.mkdir(mode=0o700, parents=True, exist_ok=True)
        tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
        tmp.write_bytes(marshal.dumps(data))
        os.chmod(tmp, 0o600)
        os.replace(tmp, path)
    except (OSError, ValueError):
        pass
