"""Long fuzzing campaigns: `python -m tests.fuzz --count 100000 --seed 1 --jobs 2`.

Runs generated effects and mutants of the real inputs (or every truncation of them, with
--truncations) through the whole compiler on --jobs processes, prints progress and a summary
(inputs, verdicts, internal errors, the slowest input, throughput) and saves each failing input as
<out>/<id>.fx with <out>/<id>.txt saying what went wrong and how to run it again.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import sys
import time
from pathlib import Path

from . import campaign_ids, kind_of, make_input, truncation_ids
from .harness import FAILURES, SLOW_SECONDS, SLOW_SIZE, Summary, Validator, judge

_validator: Validator | None = None
_out: Path | None = None


def _init(validate: bool, out: str) -> None:
    global _validator, _out
    _validator = Validator() if validate else None
    _out = Path(out)
    judge(make_input("gen/glsl330/warm-up"), None)   # parser tables, catalogues: not an input's time


def _file_name(input_id: str) -> str:
    return input_id.replace("/", "__").replace(":", "_")


def _run(input_id: str):
    try:
        inp = make_input(input_id)
    except Exception as e:  # a broken id or corpus: say so, do not stop the campaign
        from .harness import Outcome
        return kind_of(input_id), Outcome(input_id, "internal", 0.0, 0.0, 0, f"making the input failed: {e!r}")
    outcome = judge(inp, _validator)
    if outcome.failed and _out is not None:
        _out.mkdir(parents=True, exist_ok=True)
        base = _out / _file_name(input_id)
        base.with_suffix(".fx").write_text(inp.text, encoding="utf-8", errors="surrogatepass")
        base.with_suffix(".txt").write_text(
            f"id: {input_id}\nverdict: {outcome.verdict}\ntarget: {inp.target}\ncompiled as: {inp.name}\n"
            f"cpu: {outcome.cpu:.3f} s, size: {outcome.size} bytes\n"
            f"again: python -m tests.fuzz --replay '{input_id}'\n\n{outcome.detail}\n", encoding="utf-8")
    outcome.detail = outcome.detail[:2000]
    return kind_of(input_id), outcome


def _line(s: Summary, elapsed: float) -> str:
    bad = sum(s.verdicts.get(v, 0) for v in FAILURES)
    return (f"{s.count} inputs, {bad} failing, {s.count / max(elapsed, 1e-9):.1f} inputs/s, "
            f"{elapsed:.0f} s")


def report(s: Summary, elapsed: float, jobs: int, out: str) -> str:
    lines = ["", "==== fuzz campaign summary", f"inputs:       {s.count} ("
             + ", ".join(f"{k} {v}" for k, v in sorted(s.kinds.items())) + ")",
             "verdicts:     " + ", ".join(f"{k} {v}" for k, v in sorted(s.verdicts.items())),
             f"failures:     {len(s.failures)} (internal errors: {s.verdicts.get('internal', 0)}, "
             f"hangs: {s.verdicts.get('hang', 0)}, slow: {s.verdicts.get('slow', 0)}, "
             f"glslang rejections: {s.verdicts.get('glsl-rejected', 0)}, "
             f"generated but not clean: {s.verdicts.get('not-clean', 0)}, "
             f"bad diagnostics: {s.verdicts.get('bad-diagnostic', 0)})",
             f"shaders:      {s.shaders} checked by glslangValidator ({s.validated} runs, the rest cached)"]
    if s.slowest is not None:
        lines.append(f"slowest:      {s.slowest.id}: {s.slowest.cpu:.3f} s CPU ({s.slowest.wall:.3f} s wall), "
                     f"{s.slowest.size} bytes")
    if s.slowest_small is not None:
        lines.append(f"slowest <= {SLOW_SIZE // 1000} KB: {s.slowest_small.id}: {s.slowest_small.cpu:.3f} s CPU "
                     f"(limit {SLOW_SECONDS:.0f} s), {s.slowest_small.size} bytes")
    lines.append(f"throughput:   {s.count / max(elapsed, 1e-9):.1f} inputs/s on {jobs} job(s) "
                 f"({elapsed:.0f} s wall, {s.cpu:.0f} s CPU in compiles)")
    if s.failures:
        lines.append(f"saved:        {len(s.failures)} failing input(s) under {out}/")
        for o in s.failures[:20]:
            lines.append(f"  {o.verdict:14s} {o.id}: {o.detail.splitlines()[0][:150] if o.detail else ''}")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m tests.fuzz", description=__doc__.splitlines()[0])
    p.add_argument("--count", type=int, default=100_000, help="inputs to run (default 100000)")
    p.add_argument("--seed", type=int, default=1, help="campaign seed: the same seed makes the same inputs")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="worker processes")
    p.add_argument("--generated", type=float, default=0.3, help="share of generated effects (default 0.3)")
    p.add_argument("--truncations", metavar="SEED", nargs="?", const="*",
                   help="instead: every truncation of one seed (a name like effects/bloom.fx) or of all")
    p.add_argument("--out", default="fuzz-failures", help="where failing inputs are saved")
    p.add_argument("--no-validate", action="store_true", help="skip glslangValidator")
    p.add_argument("--time-limit", type=float, default=None, metavar="S", help="stop after S seconds")
    p.add_argument("--replay", metavar="ID", help="run one input again and print it with its verdict")
    args = p.parse_args(argv)

    if args.replay:
        inp = make_input(args.replay)
        o = judge(inp, None if args.no_validate else Validator())
        print(inp.text)
        print(f"---- {o.id}: {o.verdict} ({inp.target}, compiled as {inp.name}), {o.cpu:.3f} s CPU, {o.size} bytes")
        if o.detail:
            print(o.detail)
        return 1 if o.failed else 0

    if args.truncations:
        ids = list(truncation_ids(None if args.truncations == "*" else args.truncations))[:args.count]
    else:
        ids = list(campaign_ids(args.count, args.seed, args.generated))
    summary = Summary()
    start = last = time.perf_counter()
    jobs = max(1, args.jobs)
    ctx = multiprocessing.get_context("fork" if sys.platform != "win32" else "spawn")
    with ctx.Pool(jobs, initializer=_init, initargs=(not args.no_validate, args.out)) as pool:
        try:
            for kind, outcome in pool.imap_unordered(_run, ids, chunksize=4):
                summary.add(outcome, kind)
                now = time.perf_counter()
                if outcome.failed:
                    print(f"FAIL {outcome.verdict}: {outcome.id}", file=sys.stderr, flush=True)
                if now - last > 15:
                    print(_line(summary, now - start), file=sys.stderr, flush=True)
                    last = now
                if args.time_limit is not None and now - start > args.time_limit:
                    pool.terminate()
                    break
        except KeyboardInterrupt:
            pool.terminate()
    print(report(summary, time.perf_counter() - start, jobs, args.out))
    return 1 if summary.failures else 0


if __name__ == "__main__":
    sys.exit(main())
