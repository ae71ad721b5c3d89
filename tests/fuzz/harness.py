"""One fuzz input through the whole compiler, and the verdict on what happened.

The promises checked (issue 8):

* no exception escapes the compiler, and no diagnostic says `internal` (`fxc check` would exit
  with status 3): verdict `internal`;
* every diagnostic points into the input (or a file it includes) and renders as text and JSON:
  `bad-diagnostic`;
* a generated effect compiles without an error: `not-clean`;
* every shader of an effect that compiles is accepted by glslangValidator: `glsl-rejected`;
* an input of at most 10 KB takes at most 2 s of CPU time (CPU, not wall time, so that other work
  on the machine does not make a fast input look slow): `slow`; one still running after
  `HANG_SECONDS` is stopped: `hang`.

glslangValidator runs once per distinct shader (a cache by source text) through the wheel's binary
(`fxc.conformance.tools`, the same verdict as `fxc.backend.spirv.check_glsl` without the Python
launcher's start-up).  Where glslang itself falls short (it does not implement GL_ARB_gpu_shader5's
integer functions for `#version 330`) the shader is counted as `glslang-limit`, not rejected.
"""

from __future__ import annotations

import hashlib
import re
import signal
import threading
import time
import traceback
from contextlib import contextmanager
from dataclasses import dataclass, field

from fxc.diagnostics import render_all, to_json
from fxc.pipeline import Options, compile_source

SLOW_SECONDS = 2.0
SLOW_SIZE = 10_000
HANG_SECONDS = 60.0
FAILURES = ("internal", "bad-diagnostic", "not-clean", "glsl-rejected", "slow", "hang")


@dataclass
class Input:
    id: str                     # how to make it again (see tests.fuzz.make_input)
    text: str
    name: str                   # the file it is compiled as: its directory decides what #include finds
    target: str = "glsl330"
    options: Options | None = None
    expect_clean: bool = False  # a generated effect: must compile without errors


@dataclass
class Outcome:
    id: str
    verdict: str                # ok | errors (the input has errors: fine) | one of FAILURES
    cpu: float                  # seconds of CPU time the compile took
    wall: float
    size: int                   # bytes of UTF-8
    detail: str = ""
    shaders: int = 0
    validated: int = 0          # glslang runs (the cache answered the others)

    @property
    def failed(self) -> bool:
        return self.verdict in FAILURES


class Hang(Exception):
    pass


@contextmanager
def deadline(seconds: float):
    """Raise Hang in the running code after `seconds` (main thread of a process only)."""
    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "setitimer"):
        yield
        return

    def ring(signum, frame):
        raise Hang()

    old = signal.signal(signal.SIGALRM, ring)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


class Validator:
    """glslangValidator's verdicts, one run per distinct shader."""

    def __init__(self):
        from fxc.conformance.tools import check_glsl

        self.check_glsl = check_glsl
        self.cache: dict[str, tuple[bool, str]] = {}
        self.runs = 0

    def check(self, source: str, stage: str) -> tuple[bool, str, bool]:
        """(accepted, log, ran glslang this time)."""
        key = hashlib.sha1(f"{stage}\0{source}".encode()).hexdigest()
        hit = self.cache.get(key)
        if hit is not None:
            return hit[0], hit[1], False
        ok, log = self.check_glsl(source, stage)
        self.runs += 1
        if len(self.cache) > 50_000:
            self.cache.clear()
        self.cache[key] = (ok, log)
        return ok, log, True


def diagnostic_problem(result) -> str | None:
    """What is wrong with the diagnostics of a run (None when nothing is)."""
    files = {id(f) for f in result.sources.files}
    for d in result.diags:
        for what, span in [("diagnostic", d.span)] + [("note", n.span) for n in d.notes]:
            if span is None:
                if what == "diagnostic" and d.code not in ("too-many-errors",):
                    return f"{what} without a location: {d.code}: {d.message}"
                continue
            f = span.file
            if id(f) not in files:
                return f"{what} in a file of another run: {d.message}"
            if not 0 <= span.start <= span.end <= len(f.text):
                return f"{what} span [{span.start}, {span.end}) outside {f.name} ({len(f.text)} chars): {d.message}"
            line, col = f.physical_line_col(span.start)
            if not (1 <= line <= len(f.line_starts) and col >= 1):
                return f"{what} at physical {line}:{col}: {d.message}"
            _, line, col = span.location()
            if line < 1 or col < 1:
                return f"{what} reported at {line}:{col}: {d.message}"
    try:
        render_all(result.diags)
        to_json(result.diags)
    except Exception:
        return "rendering the diagnostics raised:\n" + traceback.format_exc(limit=-8)
    return None


def judge(inp: Input, validator: Validator | None, hang_seconds: float = HANG_SECONDS) -> Outcome:
    """Compile one input for its target and check every promise."""
    size = len(inp.text.encode("utf-8", "surrogatepass"))
    cpu0, wall0 = time.process_time(), time.perf_counter()

    def outcome(verdict: str, detail: str = "", **kw) -> Outcome:
        return Outcome(inp.id, verdict, time.process_time() - cpu0, time.perf_counter() - wall0, size, detail, **kw)

    try:
        with deadline(hang_seconds):
            result = compile_source(inp.text, inp.name, inp.target, inp.options)
    except Hang:
        return outcome("hang", f"still compiling after {hang_seconds:.0f} s")
    except RecursionError:
        return outcome("internal", "RecursionError:\n" + traceback.format_exc(limit=-8))
    except Exception as e:
        return outcome("internal", f"{type(e).__name__}: {e}\n" + traceback.format_exc(limit=-8))
    cpu, wall = time.process_time() - cpu0, time.perf_counter() - wall0
    internal = [d for d in result.diags if d.code == "internal"]
    if internal:
        return Outcome(inp.id, "internal", cpu, wall, size, render_all(internal))
    problem = diagnostic_problem(result)
    if problem is not None:
        return Outcome(inp.id, "bad-diagnostic", cpu, wall, size, problem)
    if inp.expect_clean and not result.ok:
        errors = [d for d in result.diags if d.severity.value == "error"]
        return Outcome(inp.id, "not-clean", cpu, wall, size, render_all(errors[:5]))
    shaders = validated = 0
    if result.ok and validator is not None:
        for cp in result.passes:
            for stage, source in cp.sources.items():
                shaders += 1
                ok, log, ran = validator.check(source, stage)
                validated += ran
                if ok:
                    continue
                detail = f"glslangValidator rejects the {stage} shader of pass '{cp.technique}.{cp.name}':\n" \
                         f"{log.strip()}\n---- the shader\n{source}"
                return Outcome(inp.id, "glsl-rejected", cpu, wall, size, detail, shaders, validated)
    if size <= SLOW_SIZE and cpu > SLOW_SECONDS:
        return Outcome(inp.id, "slow", cpu, wall, size, f"{cpu:.2f} s of CPU for {size} bytes",
                       shaders, validated)
    verdict = "ok" if result.ok else "errors"
    return Outcome(inp.id, verdict, cpu, wall, size, "", shaders, validated)


# --------------------------------------------------------------------------- shrinking

_PIECES = re.compile(r"//[^\n]*|/\*.*?\*/|\"(?:[^\"\\\n]|\\.)*\"|[A-Za-z_]\w*|\.?\d[\w.]*|\s+|.", re.S)


def shrink(text: str, still_fails, budget: int = 300) -> str:
    """A smaller text for which `still_fails(text)` holds: whole lines, then tokens, removed
    greedily in halving chunks (delta debugging), within `budget` trials."""
    for split in (lambda t: t.splitlines(keepends=True), _PIECES.findall):
        parts = split(text)
        chunk = max(1, len(parts) // 2)
        while chunk >= 1 and budget > 0:
            k = 0
            while k < len(parts) and budget > 0:
                trial = parts[:k] + parts[k + chunk:]
                budget -= 1
                if trial and still_fails("".join(trial)):
                    parts = trial
                else:
                    k += chunk
            chunk //= 2
        text = "".join(parts)
    return text


@dataclass
class Summary:
    """Figures of a run of many inputs."""

    count: int = 0
    verdicts: dict[str, int] = field(default_factory=dict)
    kinds: dict[str, int] = field(default_factory=dict)
    shaders: int = 0
    validated: int = 0
    cpu: float = 0.0
    slowest: Outcome | None = None
    slowest_small: Outcome | None = None    # the slowest of at most SLOW_SIZE bytes
    failures: list[Outcome] = field(default_factory=list)

    def add(self, o: Outcome, kind: str) -> None:
        self.count += 1
        self.verdicts[o.verdict] = self.verdicts.get(o.verdict, 0) + 1
        self.kinds[kind] = self.kinds.get(kind, 0) + 1
        self.shaders += o.shaders
        self.validated += o.validated
        self.cpu += o.cpu
        if self.slowest is None or o.cpu > self.slowest.cpu:
            self.slowest = o
        if o.size <= SLOW_SIZE and (self.slowest_small is None or o.cpu > self.slowest_small.cpu):
            self.slowest_small = o
        if o.failed:
            self.failures.append(o)
