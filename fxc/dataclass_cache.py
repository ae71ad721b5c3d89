"""`dataclass` as the standard library's, with the code of the methods it writes kept between runs.

`dataclasses` writes every method it adds (`__init__`, a frozen class's `__setattr__` and
`__delattr__`, ...) as source text and compiles that text when the class is made.  fxc's ~150
dataclasses mean ~650 small compiles on every start: on Python 3.11 two thirds of the import time of
`fxc compile`.  This `dataclass` makes the very same class from the very same text, but compiles
each distinct text once per user and Python: the code objects are kept, as marshal data like a
`.pyc` file, in the per-user cache (`fxc.cache`).  Texts are looked up whole, so a changed class
only adds entries, and a process that adds none writes nothing.

A class without a docstring gets `Name(field, ...)` as its `__doc__`, written here: the standard
library would print the signature with `inspect`, which costs as much again as the cached code.

The standard library offers no hook for this: while a class is made, the name `exec` in the
`dataclasses` module is pointed at `_exec` below, which runs the cached code.  A Python whose
`dataclasses` does not call `exec` by that name makes its classes as usual, with nothing cached.
"""

from __future__ import annotations

import atexit
import dataclasses
import sys
from importlib.util import MAGIC_NUMBER
from types import CodeType

from . import cache

__all__ = ["dataclass"]

# Bytecode is specific to the interpreter and its bytecode version: both name the file.
_PATH = cache.cache_file(f"dataclasses-{sys.implementation.cache_tag}-{MAGIC_NUMBER.hex()}.marshal")
# Past this many entries (old versions' texts piling up), only this process's texts are kept.
_MAX_ENTRIES = 4000

_code: dict[str, CodeType] | None = None
_used: set[str] = set()
_added = False


def _table() -> dict[str, CodeType]:
    global _code
    if _code is None:
        data = cache.load(_PATH)
        _code = data if isinstance(data, dict) else {}
        atexit.register(_save)
    return _code


def _exec(text, globals=None, locals=None):
    global _added
    table = _table()
    code = table.get(text)
    if type(code) is not CodeType:
        code = table[text] = compile(text, "<string>", "exec")
        _added = True
    _used.add(text)
    exec(code, globals, locals)


def _save() -> None:
    if not _added:
        return
    table = _table()
    if len(table) > _MAX_ENTRIES:
        table = {text: code for text, code in table.items() if text in _used}
    cache.store(_PATH, table)


def dataclass(cls=None, /, **options):
    """`dataclasses.dataclass(cls, **options)`, the generated methods' code taken from the cache."""
    def wrap(cls):
        undocumented = cls.__dict__.get("__doc__") is None
        if undocumented:
            cls.__doc__ = cls.__name__
        before = dataclasses.__dict__.get("exec")
        dataclasses.exec = _exec
        try:
            cls = dataclasses.dataclass(**options)(cls)
        finally:
            if before is None:
                del dataclasses.exec
            else:
                dataclasses.exec = before
        if undocumented:
            cls.__doc__ = f"{cls.__name__}({', '.join(f.name for f in dataclasses.fields(cls))})"
        return cls

    return wrap if cls is None else wrap(cls)
