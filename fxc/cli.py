"""The `fxc` command.  Thin: parses arguments, calls the library, prints diagnostics.

Exit codes: 0 clean (warnings allowed), 1 errors in the input, 2 usage or I/O problems,
3 an internal error (a bug in fxc, reported without a traceback).
"""

from __future__ import annotations

import argparse
import sys
from typing import Sequence

EXIT_OK, EXIT_ERRORS, EXIT_USAGE, EXIT_INTERNAL = 0, 1, 2, 3


class _ArgumentParser(argparse.ArgumentParser):
    def error(self, message):  # argparse exits with 2 too; keep its message format
        self.print_usage(sys.stderr)
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def _add_frontend_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("-I", dest="include_dirs", action="append", default=[], metavar="DIR",
                   help="add DIR to the #include search path")
    p.add_argument("-D", dest="defines", action="append", default=[], metavar="NAME[=VALUE]",
                   help="define a preprocessor macro")
    p.add_argument("--diagnostics-format", choices=("text", "json"), default="text",
                   help="how to print diagnostics (default: text)")


def _options(args):
    from .pipeline import Options
    from .preprocess import parse_define

    return Options(defines=dict(parse_define(d) for d in args.defines),
                   include_dirs=list(args.include_dirs))


def _emit(diags, fmt: str) -> None:
    from .diagnostics import render_all, to_json

    if fmt == "json":
        sys.stdout.write(to_json(diags) + "\n")
    else:
        sys.stderr.write(render_all(diags))


def cmd_check(args) -> int:
    from .pipeline import compile_file

    options = _options(args)
    status = EXIT_OK
    everything = []
    for path in args.files:
        try:
            result = compile_file(path, "glsl330", options)  # lowering finds errors too
        except OSError as e:
            sys.stderr.write(f"fxc: error: cannot read '{path}': {e.strerror or e}\n")
            status = max(status, EXIT_USAGE)
            continue
        except Exception as e:  # a bug in fxc: name the input, go on with the others
            sys.stderr.write(f"{path}: internal error: {type(e).__name__}: {e}\n"
                             "This is a bug in fxc; please report it with this input.\n")
            status = max(status, EXIT_INTERNAL)
            continue
        everything += result.diags.items
        if not result.ok:
            status = max(status, EXIT_ERRORS)
    _emit(everything, args.diagnostics_format)
    return status


def cmd_compile(args) -> int:
    import json
    import os

    from .pipeline import compile_file

    options = _options(args)
    if args.entry or args.profile:
        return _compile_plain(args, options)
    try:
        result = compile_file(args.file, args.target, options, args.technique, getattr(args, "pass"))
    except OSError as e:
        sys.stderr.write(f"fxc: error: cannot read '{args.file}': {e.strerror or e}\n")
        return EXIT_USAGE
    _emit(result.diags.items, args.diagnostics_format)
    if not result.ok:
        return EXIT_ERRORS
    stem = os.path.splitext(os.path.basename(args.file))[0]
    files, outputs = {}, []
    for cp in result.passes:
        names = {}
        for stage in cp.sources:
            ext = {"vs": "vert", "ps": "frag"}[stage]
            if args.target == "spirv":
                names[stage] = f"{stem}.{cp.technique}.{cp.name}.{ext}.spv"
                outputs.append((names[stage], cp.spirv[stage]))
            else:
                names[stage] = f"{stem}.{cp.technique}.{cp.name}.{ext}"
                outputs.append((names[stage], cp.sources[stage]))
        files[(cp.technique, cp.name)] = names
    reflection = json.dumps(result.reflection(files), indent=2)
    if args.output == "-":
        for name, data in outputs:
            if isinstance(data, bytes):
                sys.stderr.write("fxc: error: SPIR-V is binary; write it to a directory with -o DIR\n")
                return EXIT_USAGE
            sys.stdout.write(f"// ---- {name}\n{data}")
        sys.stdout.write(f"// ---- {stem}.json\n{reflection}\n")
        return EXIT_OK
    try:
        os.makedirs(args.output, exist_ok=True)
        for name, data in outputs + [(f"{stem}.json", reflection + "\n")]:
            mode = "wb" if isinstance(data, bytes) else "w"
            with open(os.path.join(args.output, name), mode) as fh:
                fh.write(data)
    except OSError as e:
        sys.stderr.write(f"fxc: error: cannot write to '{args.output}': {e.strerror or e}\n")
        return EXIT_USAGE
    return EXIT_OK


def _compile_plain(args, options) -> int:
    """`fxc compile x.hlsl -E main -T ps_3_0`: one entry point, as HLSL users expect."""
    import os

    if not (args.entry and args.profile):
        sys.stderr.write("fxc: error: plain-shader mode needs both -E ENTRY and -T PROFILE\n")
        return EXIT_USAGE
    stage = args.profile[:2].lower()
    if stage not in ("vs", "ps"):
        sys.stderr.write(f"fxc: error: '{args.profile}' is not a vertex or pixel shader profile\n")
        return EXIT_USAGE
    try:
        with open(args.file, "rb") as fh:
            from .source import decode
            text = decode(fh.read())
    except OSError as e:
        sys.stderr.write(f"fxc: error: cannot read '{args.file}': {e.strerror or e}\n")
        return EXIT_USAGE
    state = "VertexShader" if stage == "vs" else "PixelShader"
    wrapper = f"\ntechnique fxc_plain {{ pass main {{ {state} = compile {args.profile} {args.entry}(); }} }}\n"
    from .pipeline import Options, compile_source
    inc = list(options.include_dirs) + [os.path.dirname(os.path.abspath(args.file))]
    result = compile_source(text + wrapper, args.file, args.target, Options(options.defines, inc, single_stage=True))
    _emit(result.diags.items, args.diagnostics_format)
    if result.diags.has_errors or not result.passes:
        return EXIT_ERRORS
    src = result.passes[0].sources.get(stage)
    if src is None:
        return EXIT_ERRORS
    if args.output == "-":
        sys.stdout.write(src)
    else:
        stem = os.path.splitext(os.path.basename(args.file))[0]
        os.makedirs(args.output, exist_ok=True)
        with open(os.path.join(args.output, f"{stem}.{'vert' if stage == 'vs' else 'frag'}"), "w") as fh:
            fh.write(src)
    return EXIT_OK


def cmd_conformance(args) -> int:
    """Runs the conformance suite on the current GL driver; prints (and writes) the table."""
    from .conformance import report
    from .conformance.gl import RenderError
    from .conformance.runner import run

    try:
        runner, results = run(args.target, args.area or None)
    except (RenderError, OSError, FileNotFoundError) as e:
        sys.stderr.write(f"fxc: error: cannot run the conformance suite: {e}\n")
        return EXIT_USAGE
    summary = report.summarize(results, args.target, runner.mode)
    sys.stdout.write(report.text(summary))
    if args.report:
        try:
            report.write(summary, args.report)
        except OSError as e:
            sys.stderr.write(f"fxc: error: cannot write '{args.report}': {e.strerror or e}\n")
            return EXIT_USAGE
    return EXIT_OK if summary["total"]["failed"] == 0 else EXIT_ERRORS


def _parse_set(items, effect):
    """`--set name=value` (vectors as 1,0,0): values checked against the parameter and UIMin/UIMax."""
    params, problems = {}, []
    for item in items:
        name, sep, text = item.partition("=")
        param = effect.parameter(name.strip())
        if not sep or param is None:
            problems.append(f"--set {item}: " + ("expected NAME=VALUE" if not sep else f"no parameter '{name}'"))
            continue
        try:
            values = [float(x) for x in text.split(",")]
        except ValueError:
            problems.append(f"--set {item}: '{text}' is not a number or a list of numbers")
            continue
        from .semantic import types as T
        want = T.components(param.type)
        if len(values) != want and len(values) != 1:
            problems.append(f"--set {item}: '{name}' is a {param.type} and takes {want} value(s)")
            continue
        for bound, test in (("UIMin", lambda v, b: v < b), ("UIMax", lambda v, b: v > b)):
            a = param.annotation(bound)
            if a is not None and isinstance(a.value, (int, float)) and any(test(v, a.value) for v in values):
                sys.stderr.write(f"fxc: warning: --set {item}: outside {bound} = {a.value}\n")
        params[param.name] = values[0] if len(values) == 1 else tuple(values)
    return params, problems


def cmd_render(args) -> int:
    from .runtime.context import ContextError
    from .runtime.runner import EffectRunner, RenderError

    try:
        w, h = (int(x) for x in args.size.lower().split("x"))
    except ValueError:
        sys.stderr.write(f"fxc: error: --size takes WxH, not '{args.size}'\n")
        return EXIT_USAGE
    try:
        runner = EffectRunner(args.file, size=(w, h), mesh=args.mesh, options=_options(args))
    except RenderError as e:
        sys.stderr.write(str(e))
        return EXIT_ERRORS
    except (ContextError, OSError) as e:
        sys.stderr.write(f"fxc: error: {e}\n")
        return EXIT_USAGE
    params, problems = _parse_set(args.set, runner.effect)
    if problems:
        sys.stderr.write("".join(f"fxc: error: {p}\n" for p in problems))
        return EXIT_USAGE
    try:
        frame = None
        for k in range(max(1, args.frames)):
            frame = runner.render(args.technique, params, args.time + k / 60.0)
    except RenderError as e:
        sys.stderr.write(f"fxc: error: {e}\n")
        return EXIT_ERRORS
    for warning in frame.warnings:
        sys.stderr.write(f"{args.file}: warning: {warning}\n")
    from PIL import Image
    Image.fromarray(frame.image, "RGBA").save(args.output)
    runner.release()
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    p = _ArgumentParser(prog="fxc", description="Compile and run Direct3D / FX Composer effect files.")
    from . import __version__

    p.add_argument("--version", action="version", version=f"fxc {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_ArgumentParser)
    check = sub.add_parser("check", help="report every error and warning in effect files")
    check.add_argument("files", nargs="+", metavar="FILE")
    _add_frontend_options(check)
    check.set_defaults(run=cmd_check)
    comp = sub.add_parser("compile", help="compile an effect's passes to GLSL or SPIR-V, with reflection JSON")
    comp.add_argument("file", metavar="FILE")
    comp.add_argument("-t", "--target", choices=("glsl330", "es300", "glsl450", "spirv"), default="glsl330")
    comp.add_argument("--technique", metavar="T", help="only this technique")
    comp.add_argument("--pass", metavar="P", help="only passes of this name")
    comp.add_argument("-o", "--output", default=".", metavar="DIR|-",
                      help="output directory (default: the current one), or - for standard output")
    comp.add_argument("-E", dest="entry", metavar="ENTRY", help="plain-shader mode: the entry point")
    comp.add_argument("-T", dest="profile", metavar="PROFILE", help="plain-shader mode: vs_3_0, ps_3_0, ...")
    _add_frontend_options(comp)
    comp.set_defaults(run=cmd_compile)
    from .conformance import AREAS

    conf = sub.add_parser("conformance", help="run the conformance suite on this GL driver and print its table")
    conf.add_argument("--target", choices=("glsl330", "es300", "glsl450", "spirv"), default="glsl330")
    conf.add_argument("--area", action="append", choices=AREAS, metavar="A",
                      help=f"only this area (repeatable): {', '.join(AREAS)}")
    conf.add_argument("--report", metavar="FILE", help="also write the table: FILE.json or FILE.md")
    conf.set_defaults(run=cmd_conformance)
    rend = sub.add_parser("render", help="render a technique of an effect to a PNG image")
    rend.add_argument("file", metavar="FILE")
    rend.add_argument("--technique", metavar="T", help="the technique (default: the effect's Script or the first)")
    rend.add_argument("--mesh", default="sphere", metavar="NAME|file.obj",
                      help="sphere, torus, cube, plane, cylinder, quad, or a Wavefront OBJ file")
    rend.add_argument("--size", default="512x512", metavar="WxH")
    rend.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="set a parameter (vectors as 1,0,0)")
    rend.add_argument("--time", type=float, default=0.0, metavar="T", help="the Time semantic, in seconds")
    rend.add_argument("--frames", type=int, default=1, metavar="N", help="render N frames, keep the last")
    rend.add_argument("-o", "--output", default="out.png", metavar="out.png")
    _add_frontend_options(rend)
    rend.set_defaults(run=cmd_render)
    return p


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "run", None):
        parser.print_help(sys.stderr)
        return EXIT_USAGE
    try:
        return args.run(args)
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:
        return EXIT_OK
    except Exception as e:  # a bug in fxc: say so plainly, never a traceback
        sys.stderr.write(f"fxc: internal error: {type(e).__name__}: {e}\n"
                         "This is a bug in fxc; please report it with the input that caused it.\n")
        return EXIT_INTERNAL


if __name__ == "__main__":
    sys.exit(main())
