"""Which files an effect may make fxc open.

An effect is untrusted input: a file downloaded with a model, an editor buffer.  The paths it names
(`#include` headers now, `ResourceName` textures in the runtime) may lead only into the effect's own
directory tree and the `-I` directories; anything else (an absolute path elsewhere, a `..` escape,
a symbolic link that leads out) is refused unless the user allows it explicitly (`--allow-path DIR`,
`Options.allow_paths`).  This module only decides; the caller reports the refusal as a diagnostic.

Decisions are made on the path as the operating system resolves it (`os.path.realpath`: symbolic
links followed, `..` collapsed after them), so a link inside the tree that points out is refused
and a link that stays inside is fine.  A root given through a symbolic link counts by both names.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence

__all__ = ["Confinement", "safe_file_name"]


def _norm(path: str) -> str:
    return os.path.normcase(os.path.normpath(os.path.abspath(path)))


def _real(path: str) -> str:
    return os.path.normcase(os.path.realpath(path))


def _inside(path: str, roots: Iterable[str]) -> bool:
    """Whether the normalised `path` is one of `roots` or lies below one."""
    for root in roots:
        if path == root or path.startswith(root if root.endswith(os.sep) else root + os.sep):
            return True
    return False


def _has_parent_step(written: str) -> bool:
    return ".." in written.replace("\\", "/").split("/")


class Confinement:
    """The directories an effect's paths may lead into.

    `roots` are the effect's directory (first, when made by `for_effect`) and the `-I`
    directories; `allowed` are directories or single files the user allowed explicitly.
    `check(path)` says why a path may not be opened, or None when it may.
    """

    def __init__(self, roots: Sequence[str], allowed: Sequence[str] = (), *, effect_dir: str | None = None):
        self.roots = tuple(dict.fromkeys(os.path.abspath(r) for r in roots if r))
        self.allowed = tuple(dict.fromkeys(os.path.abspath(a) for a in allowed if a))
        self.effect_dir = os.path.abspath(effect_dir) if effect_dir else None
        everything = self.roots + self.allowed
        self._real = tuple(dict.fromkeys(_real(p) for p in everything))
        # for the check made before looking at the disk: both the names given and what they resolve
        # to, without case (include names are matched without case, as on Windows)
        self._lexical = tuple(dict.fromkeys([_norm(p) for p in everything] + list(self._real)))
        self._folded = tuple(dict.fromkeys(p.casefold() for p in self._lexical))

    @classmethod
    def for_effect(cls, effect_path: str, include_dirs: Sequence[str] = (),
                   allowed: Sequence[str] = ()) -> "Confinement":
        """The confinement of an effect file: its directory tree, the -I directories, `allowed`.
        (Text held in memory under a made-up name counts as a file of the current directory.)"""
        here = os.path.dirname(os.path.abspath(effect_path))
        return cls([here, *include_dirs], allowed, effect_dir=here)

    # ------------------------------------------------------------------ decisions

    def may_lead_inside(self, path: str) -> bool:
        """A check on the name alone, before the disk is looked at: False when `path` (made
        absolute, `..` collapsed, case ignored) lies outside every root, so there is no point
        looking for it.  Only a first sieve: `check` decides on what the name resolves to."""
        return _inside(_norm(path).casefold(), self._folded)

    def check(self, path: str, written: str | None = None) -> str | None:
        """None when `path` may be opened; else why not, as a clause for a message.  `written`
        is the name as the effect wrote it (for the wording: absolute, '..')."""
        real = _real(path)
        if _inside(real, self._real):
            return None
        lexical = _norm(path)
        outside = f"outside {self.describe()}"
        if _inside(lexical, self._lexical):
            return f"a symbolic link leads to '{os.path.realpath(path)}', {outside}"
        shown = os.path.normpath(os.path.abspath(path))
        if written is not None and os.path.isabs(written.replace("\\", "/")):
            return f"the absolute path '{shown}' is {outside}"
        if written is not None and _has_parent_step(written):
            return f"'..' leads to '{shown}', {outside}"
        return f"'{shown}' is {outside}"

    def allows(self, path: str) -> bool:
        return self.check(path) is None

    def hint(self, path: str) -> str:
        """How to allow `path`: the option naming the directory it lies in."""
        return f"--allow-path {os.path.dirname(os.path.normpath(os.path.abspath(path)))}"

    def refusal(self, written: str, path: str) -> str | None:
        """Why `path` (written `written` in the effect) is refused and how to allow it, or None
        when it is allowed: `'..' leads to '/a/x.fxh', outside ...; to allow it, pass ...`."""
        reason = self.check(path, written)
        if reason is None:
            return None
        return f"{reason}; to allow it, pass {self.hint(path)} (or add its directory with -I)"

    def describe(self) -> str:
        """The places paths may lead, as a user reads them."""
        parts = []
        others = list(self.roots)
        if self.effect_dir is not None and others and others[0] == self.effect_dir:
            parts.append(f"the effect's directory tree ({others.pop(0)})")
        if others:
            label = "the -I directories" if self.effect_dir is not None else "the directories"
            parts.append(f"{label} ({', '.join(others)})")
        if self.allowed:
            parts.append(f"the allowed paths ({', '.join(self.allowed)})")
        return " and ".join(parts) if len(parts) < 3 else ", ".join(parts[:-1]) + " and " + parts[-1]


# --------------------------------------------------------------------------- output names

_UNSAFE = frozenset('/\\:*?"<>|\0')


def safe_file_name(name: str) -> str:
    """`name` as one harmless file name component: path separators, drive colons, control
    characters and other characters file systems refuse become '_', and names made of dots
    only ('.', '..') are prefixed, so joining it to an output directory stays in that directory."""
    cleaned = "".join("_" if c in _UNSAFE or ord(c) < 32 else c for c in name)
    if not cleaned or set(cleaned) == {"."}:
        cleaned = "_" + cleaned
    return cleaned
