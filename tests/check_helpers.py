"""Helpers of the checker tests: check a source, look into the typed IR and the effect model."""

from __future__ import annotations

from fxc.diagnostics import render_all
from fxc.pipeline import CheckResult, check_source
from fxc.semantic import ir

# Parameters of the function that expression tests are written in: one variable of each type.
PARAMS = ("float a, float2 v2, float3 v3, float4 v4, int i, int2 i2, int3 i3, int4 i4, uint u, uint3 u3, "
          "bool b, bool2 b2, bool3 b3, half h, half3 h3, double d, float1 f1, float1x1 m11, "
          "float2x2 m22, float3x3 m33, float4x4 m44, float2x3 m23, float3x4 m34, float4x3 m43, int2x2 n22")

# A vertex and a pixel shader that any technique may use.
VS_PS = """
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS() : COLOR { return 1; }
"""
PASS_3_0 = "VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS();"


def check(src: str) -> CheckResult:
    return check_source(src, "t.fx")


def check_ok(src: str) -> CheckResult:
    """Checks src and asserts there is no error (warnings are allowed)."""
    r = check(src)
    assert not r.diags.has_errors, render_all(r.diags)
    assert r.module is not None and r.effect is not None
    return r


def check_clean(src: str) -> CheckResult:
    """Checks src and asserts there is no diagnostic at all."""
    r = check(src)
    assert not r.diags.items, render_all(r.diags)
    assert r.module is not None and r.effect is not None
    return r


def diags(src: str) -> str:
    """Every diagnostic of a check, rendered as the user sees it."""
    return render_all(check(src).diags)


def function(result: CheckResult, name: str) -> ir.Function:
    found = [f for f in result.module.functions if f.decl.name == name]
    assert len(found) == 1, [f.decl.name for f in result.module.functions]
    return found[0]


def nodes(node, kind) -> list:
    """The IR nodes of a kind under node, in source order."""
    found = [n for n in ir.walk(node) if isinstance(n, kind)]
    return sorted(found, key=lambda n: n.span.start if n.span is not None else -1)


def statement_expr(src_stmt: str, decls: str = "", params: str = PARAMS) -> tuple[ir.Expr, CheckResult]:
    """The typed IR of the last statement of `void f(PARAMS) { src_stmt; }` (an expression)."""
    r = check_ok(f"{decls}\nvoid f({params}) {{ {src_stmt}; }}")
    last = function(r, "f").body.stmts[-1]
    assert isinstance(last, ir.ExprStmt), last
    return last.expr, r


def expr_type(src_expr: str, decls: str = "") -> str:
    """The HLSL type of an expression, asserting the check gave no diagnostic."""
    r = check_clean(f"{decls}\nvoid f({PARAMS}) {{ {src_expr}; }}")
    last = function(r, "f").body.stmts[-1]
    return str(last.expr.type)


def technique(body: str, decls: str = VS_PS, keyword: str = "technique") -> str:
    return f"{decls}\n{keyword} T {{ pass P {{ {body} }} }}"


def parameter_value(src: str, name: str):
    p = check_ok(src).effect.parameter(name)
    assert p is not None, name
    return p.value
