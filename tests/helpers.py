"""Shared helpers of the test suite."""

from __future__ import annotations

from fxc.diagnostics import render_all
from fxc.pipeline import Options, parse_source
from fxc.syntax import ast as A
from fxc.syntax.printer import print_unit


def parse_ok(src: str, name: str = "t.fx", **options) -> A.TranslationUnit:
    r = parse_source(src, name, Options(**options))
    assert r.ok, render_all(r.diags)
    return r.unit


def diagnostics_of(src: str, name: str = "t.fx", **options) -> str:
    """Every diagnostic of a parse, rendered as the user sees it."""
    return render_all(parse_source(src, name, Options(**options)).diags)


def round_trip(unit: A.TranslationUnit) -> A.TranslationUnit:
    """Print the AST and parse the text again; callers compare the two ASTs."""
    return parse_ok(print_unit(unit), "printed.fx")


def only(unit: A.TranslationUnit, kind=None):
    """The single top-level declaration of a unit (of the given class)."""
    decls = [d for d in unit.decls if kind is None or isinstance(d, kind)]
    assert len(decls) == 1, decls
    return decls[0]


def first_expr(src_expr: str, decls: str = "") -> A.Expr:
    """The AST of an expression, parsed as the value of a return statement."""
    unit = parse_ok(decls + "\nfloat4 f() { return " + src_expr + "; }")
    fn = only(unit, A.Function)
    return fn.body.stmts[0].value
