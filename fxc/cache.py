"""The per-user cache: what fxc makes once and keeps between runs (the parser's table, the code of
its dataclasses' methods).

Files are marshal data under `$XDG_CACHE_HOME/fxc` (or `%LOCALAPPDATA%\\fxc`, or `~/.cache/fxc`).
The cache is an optimisation only: a missing, stale or unreadable file reads as nothing, and a
file that cannot be written is no error.  A file is replaced whole (written beside, then renamed),
so processes running at once never read half of one.  Paths are plain strings: `fxc compile` need
not import pathlib (a few milliseconds of every cold start on an interpreter that has not).
"""

from __future__ import annotations

import marshal
import os


def cache_file(name: str) -> str:
    base = os.environ.get("XDG_CACHE_HOME") or os.environ.get("LOCALAPPDATA") \
        or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "fxc", name)


def load(path: str):
    """The file's data, or None where it is missing, not marshal data, or not private to this user.

    A cache file holds code objects (fxc.dataclass_cache), so it is trusted as Python trusts its
    own bytecode caches, and a little less: on POSIX a file (or its directory) that another user
    owns or may write is not read."""
    try:
        if hasattr(os, "getuid"):
            for p in (path, os.path.dirname(path)):
                st = os.stat(p)
                if st.st_uid != os.getuid() or st.st_mode & 0o022:
                    return None
        with open(path, "rb") as fh:
            data = fh.read()
        return marshal.loads(data)
    except (OSError, ValueError, EOFError, TypeError):
        return None


def store(path: str, data) -> None:
    tmp = f"{path}.{os.getpid()}.tmp"
    try:
        os.makedirs(os.path.dirname(path), mode=0o700, exist_ok=True)
        with open(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600), "wb") as fh:
            fh.write(marshal.dumps(data))
        os.replace(tmp, path)
    except (OSError, ValueError):
        try:
            os.remove(tmp)
        except OSError:
            pass
