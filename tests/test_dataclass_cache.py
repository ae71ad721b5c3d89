"""fxc.dataclass_cache: the classes it makes are the standard library's, and the code of their
methods is compiled once per user, then read from the cache (made again when broken, never an
error when it cannot be written)."""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from fxc.dataclass_cache import dataclass

ROOT = Path(__file__).resolve().parents[1]

# In a child with its own cache: import what `fxc compile` imports, then report how many method
# texts this process had to compile.
PROBE = """
import builtins, json, sys
compiled = []
real_compile = builtins.compile
def counting_compile(source, filename, mode, *args, **kwargs):
    if filename == "<string>":
        compiled.append(source)
    return real_compile(source, filename, mode, *args, **kwargs)
builtins.compile = counting_compile
import fxc.cli, fxc.pipeline, fxc.semantic.check, fxc.lower, fxc.backend.glsl
import fxc.dataclass_cache as C
print(json.dumps({"compiled": len(compiled), "entries": len(C._table())}))
"""


def probe(cache: Path) -> dict:
    env = dict(os.environ, XDG_CACHE_HOME=str(cache), PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)
    return json.loads(r.stdout.strip().splitlines()[-1])


def cache_files(cache: Path) -> list[Path]:
    return list((cache / "fxc").glob("dataclasses-*.marshal"))


def test_first_run_compiles_and_stores_second_run_compiles_nothing(tmp_path):
    first = probe(tmp_path)
    assert first["compiled"] > 300, first  # every method of ~150 classes
    (path,) = cache_files(tmp_path)
    written = path.stat().st_mtime_ns
    second = probe(tmp_path)
    assert second == {"compiled": 0, "entries": first["entries"]}, second
    assert path.stat().st_mtime_ns == written  # nothing new: the file is not written again


def test_broken_cache_is_made_again(tmp_path):
    probe(tmp_path)
    (path,) = cache_files(tmp_path)
    path.write_bytes(b"\x00not marshal data")
    assert probe(tmp_path)["compiled"] > 300
    assert probe(tmp_path)["compiled"] == 0


@pytest.mark.skipif(not hasattr(os, "getuid"), reason="POSIX ownership and modes")
def test_cache_others_may_write_is_not_read(tmp_path):
    probe(tmp_path)
    (path,) = cache_files(tmp_path)
    path.chmod(0o666)
    assert probe(tmp_path)["compiled"] > 300  # not trusted: compiled again, and stored privately
    assert path.stat().st_mode & 0o777 == 0o600
    assert probe(tmp_path)["compiled"] == 0


def test_unwritable_cache_is_no_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("a file where the cache directory would go")
    assert probe(blocker)["compiled"] > 300


@dataclass(frozen=True)
class Cached:
    name: str
    items: tuple = ()
    weight: float = dataclasses.field(default=1.0, compare=False)


@dataclasses.dataclass(frozen=True)
class Plain:
    name: str
    items: tuple = ()
    weight: float = dataclasses.field(default=1.0, compare=False)


def test_classes_behave_as_the_standard_librarys():
    for cls in (Cached, Plain):
        a, b = cls("a", (1, 2)), cls("a", (1, 2), weight=2.0)
        assert a == b and hash(a) == hash(b)
        assert repr(a) == f"{cls.__qualname__}(name='a', items=(1, 2), weight=1.0)"
        assert dataclasses.replace(a, name="c").name == "c"
        assert [f.name for f in dataclasses.fields(a)] == ["name", "items", "weight"]
        with pytest.raises(dataclasses.FrozenInstanceError):
            a.name = "z"
        with pytest.raises(TypeError):
            cls()
    assert "exec" not in vars(dataclasses)  # the name is lent only while a class is made


def test_undocumented_class_is_named_with_its_fields():
    assert Cached.__doc__ == "Cached(name, items, weight)"

    @dataclass
    class Documented:
        """Says why."""
        x: int

    assert Documented.__doc__ == "Says why."
