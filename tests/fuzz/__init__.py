"""Fuzzing the whole compiler (issue 8).

Two sources of inputs, one harness:

* `generate`: random well-typed effects (hypothesis strategies, or a seeded random generator for
  long campaigns); each must compile with no error and give shaders glslangValidator accepts;
* `mutate`: mutants of the real inputs (demo effects and headers, conformance cases, sources in
  the tests); none may crash the compiler or give shaders glslang rejects;
* `harness.judge` runs one input and says what went wrong, if anything.

Every input has an id from which it is made again (`make_input`):

    gen/<target>/<seed>          a generated effect for glsl330, es300 or glsl450
    mut/<seed>/<n>               the n-th mutant of campaign seed <seed> (a mutant of a real
                                 input, or of a generated effect)
    trunc/<seed name>/<offset>   a real input cut at a character offset

CI runs a bounded number (tests/test_fuzz.py); long campaigns run with

    python -m tests.fuzz --count 100000 --seed 1 --jobs 2 --out fuzz-failures

which prints inputs, verdicts, internal errors, the slowest input and the throughput, and saves
every failing input (and what went wrong) under --out.  `python -m tests.fuzz --replay ID` runs one
input again and prints its verdict and text.
"""

from __future__ import annotations

import random
from pathlib import Path

from .generate import TARGETS, random_effect
from .harness import Input

ROOT = Path(__file__).resolve().parents[2]
GENERATED_NAME = str(ROOT / "tests" / "generated.fx")   # generated effects include nothing
GENERATED_SHARE = 0.3


def kind_of(input_id: str) -> str:
    return input_id.split("/", 1)[0]


def make_input(input_id: str) -> Input:
    """The input an id names (the same text for the same id, with the same test files)."""
    from . import mutate

    kind, rest = input_id.split("/", 1)
    if kind == "gen":
        target, seed = rest.split("/", 1)
        return Input(input_id, random_effect(seed, target), GENERATED_NAME, target, expect_clean=True)
    if kind == "mut":
        rng = random.Random(f"mut:{rest}")
        target = rng.choice(TARGETS)
        other = rng.choice(mutate.seeds()).text
        if rng.random() < 0.2:   # a mutant of a generated effect: close to valid, and typed
            text = mutate.mutant(rng, random_effect(f"m{rest}", target), other)
            return Input(input_id, text, GENERATED_NAME, target)
        seed = rng.choice(mutate.seeds())
        return Input(input_id, mutate.mutant(rng, seed.text, other), seed.path, target, seed.options)
    if kind == "trunc":
        name, offset = rest.rsplit("/", 1)
        seed = mutate.seed_named(name)
        target = TARGETS[int(offset) % len(TARGETS)]
        return Input(input_id, seed.text[:int(offset)], seed.path, target, seed.options)
    raise ValueError(f"not a fuzz input id: {input_id!r}")


def campaign_ids(count: int, seed: int, generated_share: float = GENERATED_SHARE):
    """The ids of a campaign: generated effects and mutants, interleaved deterministically."""
    rng = random.Random(f"campaign:{seed}")
    g = m = 0
    for _ in range(count):
        if rng.random() < generated_share:
            yield f"gen/{TARGETS[g % len(TARGETS)]}/{seed}:{g}"
            g += 1
        else:
            yield f"mut/{seed}/{m}"
            m += 1


def truncation_ids(name: str | None = None):
    """A real input cut at every character offset (one seed, or all of them)."""
    from . import mutate

    for s in mutate.seeds():
        if name is None or s.name == name:
            for k in range(len(s.text) + 1):
                yield f"trunc/{s.name}/{k}"
