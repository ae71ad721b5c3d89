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
    from .pipeline import check_file

    options = _options(args)
    status = EXIT_OK
    everything = []
    for path in args.files:
        try:
            result = check_file(path, options)
        except OSError as e:
            sys.stderr.write(f"fxc: error: cannot read '{path}': {e.strerror or e}\n")
            status = max(status, EXIT_USAGE)
            continue
        everything += result.diags.items
        if not result.ok:
            status = max(status, EXIT_ERRORS)
    _emit(everything, args.diagnostics_format)
    return status


def build_parser() -> argparse.ArgumentParser:
    p = _ArgumentParser(prog="fxc", description="Compile and run Direct3D / FX Composer effect files.")
    from . import __version__

    p.add_argument("--version", action="version", version=f"fxc {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_ArgumentParser)
    check = sub.add_parser("check", help="report every error and warning in effect files")
    check.add_argument("files", nargs="+", metavar="FILE")
    _add_frontend_options(check)
    check.set_defaults(run=cmd_check)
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
