"""The DXSAS Script interpreter: runs a technique's and its passes' `Script` commands as FX
Composer ran them (reference/DXSAS.md §4.3).

The commands were parsed and checked at compile time (fxc/semantic/script.py); this module only
executes them, against a host that owns the GL side (the runner).  A technique without a script
runs its passes in order; a pass without a script draws its geometry.  Loops read their count
when they start; `LoopGetIndex` writes the iteration number into a parameter before the body runs.
Commands with no action here (`ScriptSignature`, `Hint`, `GeometryList`, `LoopUpdate`) are
accepted; those this runtime cannot perform (`RenderPort`, `LoopByType`, `Draw=Scene` beyond the
one preview mesh) are warnings naming them.
"""

from __future__ import annotations

from typing import Protocol

from ..effect import Pass, ScriptCommand, Technique

MAX_ITERATIONS = 4096  # one loop's count; more is a mistake, not a workload


class ScriptError(Exception):
    """A script that cannot run (a name that does not resolve, a loop count out of range)."""


class Host(Protocol):
    def bind_color(self, slot: int, target: str | None) -> None: ...
    def bind_depth(self, target: str | None) -> None: ...
    def set_clear(self, what: str, parameter: str) -> None: ...
    def clear(self, what: str, slot: int) -> None: ...
    def external(self, what: str) -> None: ...
    def draw(self, technique: Technique, pass_: Pass, what: str) -> None: ...
    def number(self, parameter: str) -> float: ...
    def set_number(self, parameter: str, value: float) -> None: ...
    def warn(self, message: str) -> None: ...


_SILENT = {"ScriptSignature", "Hint", "GeometryList", "LoopUpdate", "Technique"}


def _loop_end(commands: tuple[ScriptCommand, ...], start: int) -> int:
    """Index of the LoopEnd that closes the loop opened at `start`."""
    depth = 0
    for i in range(start, len(commands)):
        c = commands[i].command
        if c in ("LoopByCount", "LoopByType"):
            depth += 1
        elif c == "LoopEnd":
            depth -= 1
            if depth == 0:
                return i
    raise ScriptError(f"'{commands[start].command}={commands[start].value}' has no LoopEnd")


class Interpreter:
    def __init__(self, host: Host, technique: Technique):
        self.host, self.technique = host, technique
        self.loops: list[tuple[int, int]] = []   # (index, count) of the enclosing loops, innermost last

    def run(self) -> None:
        if self.technique.script is None:
            for p in self.technique.passes:
                self.run_pass(p)
        else:
            self.block(self.technique.script, 0, len(self.technique.script))

    def run_pass(self, p: Pass) -> None:
        if p.script is None:
            self.host.draw(self.technique, p, "Geometry")
        else:
            self.block(p.script, 0, len(p.script), p)

    def block(self, commands: tuple[ScriptCommand, ...], start: int, end: int, current: Pass | None = None) -> None:
        i = start
        while i < end:
            c = commands[i]
            name, value = c.command, c.value
            if name in ("LoopByCount", "LoopByType"):
                close = _loop_end(commands, i)
                if name == "LoopByType":
                    self.host.warn(f"'LoopByType={value}' is not run by this runtime (no scene elements); "
                                   "its body runs once")
                    count = 1
                else:
                    count = int(self.host.number(value))
                    if not 0 <= count <= MAX_ITERATIONS:
                        raise ScriptError(f"'LoopByCount={value}': the count {count} is outside 0..{MAX_ITERATIONS}")
                for n in range(count):
                    self.loops.append((n, count))
                    try:
                        self.block(commands, i + 1, close, current)
                    finally:
                        self.loops.pop()
                i = close + 1
                continue
            self.command(c, current)
            i += 1

    def command(self, c: ScriptCommand, current: Pass | None) -> None:
        host, name, value = self.host, c.command, c.value
        if name == "Pass":
            p = next((p for p in self.technique.passes if p.name == value), None)
            if p is None:
                raise ScriptError(f"technique '{self.technique.name}' has no pass '{value}'")
            self.run_pass(p)
        elif name == "RenderColorTarget":
            host.bind_color(c.index or 0, value or None)
        elif name == "RenderDepthStencilTarget":
            host.bind_depth(value or None)
        elif name in ("ClearSetColor", "ClearSetDepth", "ClearSetStencil"):
            host.set_clear(name[len("ClearSet"):], value)
        elif name == "Clear":
            what = value.rstrip("0123456789")
            slot = int(value[len(what):] or 0)
            host.clear(what, slot)
        elif name == "ScriptExternal":
            host.external(value or "Color")
        elif name == "Draw":
            if current is None:
                raise ScriptError(f"'Draw={value}' outside a pass")
            host.draw(self.technique, current, value)
        elif name in ("LoopGetIndex", "LoopGetCount"):
            if not self.loops:
                raise ScriptError(f"'{name}={value}' outside a loop")
            index, count = self.loops[-1]
            host.set_number(value, index if name == "LoopGetIndex" else count)
        elif name == "RenderPort":
            if value:
                host.warn(f"'RenderPort={value}' is not run by this runtime: the pass renders from the camera")
        elif name == "LoopEnd":
            raise ScriptError("'LoopEnd' without a loop")
        elif name not in _SILENT:
            host.warn(f"the Script command '{name}' is not run by this runtime")
