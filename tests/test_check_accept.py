"""Inputs the checker must accept, each with what the typed IR or the effect model must say."""

from __future__ import annotations

import glob
import os

import pytest

from check_helpers import (PASS_3_0, VS_PS, check_clean, check_ok, diags, expr_type, function, nodes,
                           parameter_value, statement_expr, technique)
from fxc.effect import Preshader, Ref, ScriptCommand, ShaderBinding, StateAssignment
from fxc.pipeline import check_file
from fxc.semantic import ir
from fxc.semantic import types as T

EFFECTS = os.path.join(os.path.dirname(__file__), os.pardir, "effects")

# ---------------------------------------------------------------------------------------------
# The type of an expression.  The names come from check_helpers.PARAMS: a float, v2..v4 floatN,
# i/i2/i3/i4 int, u/u3 uint, b/b2/b3 bool, h/h3 half, d double, f1 float1, m11 float1x1,
# m22/m33/m44/m23/m34/m43 floatRxC, n22 int2x2.

EXPR_TYPES = [
    # arithmetic: the wider component type and the common shape
    ("v3 * a", "float3"), ("a * v3", "float3"), ("i + a", "float"), ("i + u", "uint"), ("u + a", "float"),
    ("i * b", "int"), ("h * a", "float"), ("h3 + h", "half3"), ("h3 * v3", "float3"), ("d * a", "double"),
    ("a / i", "float"), ("i / 2", "int"), ("i % 3", "int"), ("a % 2.0", "float"), ("f1 + v3", "float3"),
    ("m11 * m33", "float3x3"), ("f1 * f1", "float1"), ("m22 * 2", "float2x2"), ("m33 * a", "float3x3"),
    ("n22 + m22", "float2x2"), ("-u", "uint"),
    # comparisons and logic are component-wise and give bool vectors
    ("v3 > v3", "bool3"), ("v4 == a", "bool4"), ("i2 < 3", "bool2"), ("m22 == m22", "bool2x2"),
    ("b2 && b2", "bool2"), ("v3 || a", "bool3"), ("!v3", "bool3"), ("!i", "bool"),
    # bit operations
    ("~i2", "int2"), ("~u", "uint"), ("i << 2", "int"), ("u >> i", "uint"), ("i2 | u", "uint2"), ("i & b", "int"),
    # ?: with scalar and vector conditions
    ("b ? v3 : a", "float3"), ("b2 ? v2 : 0", "float2"), ("b3 ? i3 : v3", "float3"), ("a > 0 ? 1 : 2", "int"),
    ("v2.x > 0 ? i : u", "uint"),
    # swizzles, scalar swizzles, matrix swizzles and indexing
    ("v4.xyz", "float3"), ("v4.rgba", "float4"), ("v4.wzyx.x", "float"), ("v4.xxxx", "float4"),
    ("a.xxx", "float3"), ("a.x", "float"), ("i.xx", "int2"), ("v3.bgr", "float3"),
    ("m44._m00_m11", "float2"), ("m44._11_22", "float2"), ("m44._m32", "float"),
    ("m44._m00_m01_m02_m03", "float4"), ("m34._34", "float"), ("m44[2]", "float4"), ("m44[2][1]", "float"),
    ("m34[0]", "float4"), ("v4[1]", "float"),
    # constructors
    ("float4(v2, 0, 1)", "float4"), ("float4(v3, a)", "float4"), ("float4(m22)", "float4"),
    ("float2x2(v4)", "float2x2"), ("float2x2(1, 2, 3, 4)", "float2x2"), ("float3x3(v3, v3, v3)", "float3x3"),
    ("int3(v3)", "int3"), ("bool2(a, i)", "bool2"), ("float2(f1, a)", "float2"), ("float4(a.xx, v2)", "float4"),
    # casts
    ("(float2x2)v4", "float2x2"), ("(float4)m22", "float4"), ("(float3)v4", "float3"), ("(float)v4", "float"),
    ("(int3)v3", "int3"), ("(float3x3)m44", "float3x3"), ("(half)a", "half"), ("(bool3)v3", "bool3"),
    ("(float4)1", "float4"), ("(uint)a", "uint"),
    # mul in the row-vector convention
    ("mul(v4, m44)", "float4"), ("mul(m44, v4)", "float4"), ("mul(m34, v4)", "float3"), ("mul(v3, m34)", "float4"),
    ("mul(m23, m34)", "float2x4"), ("mul(m33, m33)", "float3x3"), ("mul(a, m33)", "float3x3"),
    ("mul(v3, a)", "float3"), ("mul(a, a)", "float"), ("mul(v4, v4)", "float"), ("mul(i2, n22)", "int2"),
    ("mul(v2, n22)", "float2"),
    # assignments and increments have the target's type; the comma has the last operand's
    ("i++", "int"), ("--a", "float"), ("v3 += 1", "float3"), ("v2 = v2", "float2"), ("i *= 2.5", "int"),
    ("a, v3", "float3"),
]


@pytest.mark.parametrize("src, expected", EXPR_TYPES, ids=[e for e, _ in EXPR_TYPES])
def test_expression_type(src, expected):
    assert expr_type(src) == expected


# ---------------------------------------------------------------------------------------------
# Implicit conversions become ir.Convert nodes; the node's operand keeps the written type.


def test_int_plus_float_converts_the_int():
    e, _ = statement_expr("i + a")
    assert isinstance(e.left, ir.Convert) and e.left.type == T.FLOAT and e.left.operand.type == T.INT
    assert isinstance(e.right, ir.VarRef) and not e.left.explicit


def test_scalar_splat_in_vector_arithmetic():
    e, _ = statement_expr("v3 * a")
    assert e.right.type == T.Vector(T.Kind.FLOAT, 3) and isinstance(e.right, ir.Convert)
    assert e.right.operand.type == T.FLOAT


def test_initialiser_converts_to_the_variable_type():
    r = check_clean("float f(int k) { float x = k; return x; }")
    local = nodes(function(r, "f").body, ir.Local)[0]
    assert isinstance(local.init, ir.Convert) and local.init.type == T.FLOAT and local.init.operand.type == T.INT


def test_return_value_converted_to_the_return_type():
    r = check_clean("float3 f(int k) { return k; }")
    ret = nodes(function(r, "f").body, ir.Return)[0]
    assert ret.value.type == T.Vector(T.Kind.FLOAT, 3) and ret.value.operand.type == T.INT


def test_call_argument_converted_to_the_parameter_type():
    r = check_clean("float g(float x) { return x; } float f(int k) { return g(k); }")
    call = nodes(function(r, "f").body, ir.Call)[0]
    assert isinstance(call.args[0], ir.Convert) and call.args[0].type == T.FLOAT


def test_explicit_cast_is_marked_explicit():
    e, _ = statement_expr("(int3)v3")
    assert isinstance(e, ir.Convert) and e.explicit and e.operand.type == T.Vector(T.Kind.FLOAT, 3)


def test_vector_condition_converts_to_bool_vector():
    e, _ = statement_expr("v2 ? v2 : 1")
    assert e.cond.type == T.Vector(T.Kind.BOOL, 2) and e.type == T.Vector(T.Kind.FLOAT, 2)


def test_comparison_operands_converted_to_the_common_type():
    e, _ = statement_expr("i3 < v3")
    assert e.type == T.Vector(T.Kind.BOOL, 3) and e.left.type == T.Vector(T.Kind.FLOAT, 3)


def test_struct_zero_cast():
    r = check_clean("struct S { float a; float3 b; int c[2]; }; float f() { S s = (S)0; return s.a; }")
    local = nodes(function(r, "f").body, ir.Local)[0]
    assert isinstance(local.init, ir.Convert) and local.init.explicit and str(local.init.type) == "S"


def test_constructor_keeps_its_arguments_in_order():
    e, _ = statement_expr("float4(v2, 0, 1)")
    assert isinstance(e, ir.Construct) and [str(a.type) for a in e.args] == ["float2", "int", "int"]


def test_swizzle_components_and_matrix_elements():
    e, _ = statement_expr("v4.wzx")
    assert isinstance(e, ir.Swizzle) and e.components == (3, 2, 0)
    e, _ = statement_expr("m44._m01_m32")
    assert isinstance(e, ir.MatrixSwizzle) and e.elements == ((0, 1), (3, 2))
    e, _ = statement_expr("m44._12_43")
    assert e.elements == ((0, 1), (3, 2))


def test_intrinsic_call_records_its_resolved_overload():
    e, _ = statement_expr("lerp(v3, v3, a)")
    assert isinstance(e, ir.IntrinsicCall) and e.name == "lerp"
    assert [str(t) for t in e.resolved.param_types] == ["float3", "float3", "float3"]
    assert isinstance(e.args[2], ir.Convert)


# ---------------------------------------------------------------------------------------------
# Truncation warnings, exactly as the user sees them (fxc's X3206).

TRUNCATIONS = [
    ("float3 f(float4 v) { float3 a = v; return a; }",
     "t.fx:1:33: warning: implicit truncation of vector type: 'float4' to 'float3' [truncation]\n"
     "float3 f(float4 v) { float3 a = v; return a; }\n"
     "                                ^\n"),
    ("float f(float2 v) { return v; }",
     "t.fx:1:28: warning: implicit truncation of vector type: 'float2' to 'float' [truncation]\n"
     "float f(float2 v) { return v; }\n"
     "                           ^\n"),
    ("float2 f(float2 a, float3 b) { return a + b; }",
     "t.fx:1:39: warning: implicit truncation of vector type: 'float2' and 'float3' combine as 'float2' [truncation]\n"
     "float2 f(float2 a, float3 b) { return a + b; }\n"
     "                                      ^~~~~\n"),
    ("float3x3 f(float4x4 m) { return m; }",
     "t.fx:1:33: warning: implicit truncation of vector type: 'float4x4' to 'float3x3' [truncation]\n"
     "float3x3 f(float4x4 m) { return m; }\n"
     "                                ^\n"),
    ("void g(float3 a) {} void f(float4 v) { g(v); }",
     "t.fx:1:42: warning: implicit truncation of vector type: 'float4' to 'float3' [truncation]\n"
     "void g(float3 a) {} void f(float4 v) { g(v); }\n"
     "                                         ^\n"),
    ("float3 f(float3x3 m, float4 v) { return mul(v, m); }",
     "t.fx:1:45: warning: implicit truncation of vector type: 'float4' to 'float3' [truncation]\n"
     "float3 f(float3x3 m, float4 v) { return mul(v, m); }\n"
     "                                            ^\n"),
    ("void f(float4 v) { float2 r; r = v; }",
     "t.fx:1:34: warning: implicit truncation of vector type: 'float4' to 'float2' [truncation]\n"
     "void f(float4 v) { float2 r; r = v; }\n"
     "                                 ^\n"),
]


@pytest.mark.parametrize("src, expected", TRUNCATIONS)
def test_truncation_warning(src, expected):
    r = check_ok(src)
    assert diags(src) == expected
    assert any(isinstance(n, ir.Convert) for f in r.module.functions for n in ir.walk(f.body))


# ---------------------------------------------------------------------------------------------
# Overload resolution: exact beats promotion beats conversion beats splat beats truncation.

OVERLOADS = [
    # (overloads, call, the signature chosen)
    ("float g(float x) { return 1; } float g(half x) { return 2; }", "g(a)", "float g(float x)"),
    ("float g(float x) { return 1; } float g(half x) { return 2; }", "g(h)", "float g(half x)"),
    ("float g(float x) { return 1; } float g(int x) { return 2; }", "g(h)", "float g(float x)"),      # promotion
    ("float g(float x) { return 1; } float g(int x) { return 2; }", "g(i)", "float g(int x)"),        # exact
    ("float g(float x) { return 1; } float g(int x) { return 2; }", "g(a)", "float g(float x)"),
    ("float g(float x) { return 1; } float g(float2 x) { return 2; }", "g(i)", "float g(float x)"),   # conversion > splat
    ("float g(float3 x) { return 1; } float g(float4 x) { return 2; }", "g(v4)", "float g(float4 x)"),
    ("float g(float3 x) { return 1; } float g(int4 x) { return 2; }", "g(v4)", "float g(int4 x)"),    # conversion > truncation
    ("float g(float x, float y) { return 1; } float g(float x, int y) { return 2; }", "g(a, i)",
     "float g(float x, int y)"),
    ("float g(float4 x, float4 y) { return 1; } float g(float4 x, float3 y) { return 2; }", "g(v4, v4)",
     "float g(float4 x, float4 y)"),                                                                # exact > truncation
    ("float g(float x, float4 y) { return 1; } float g(float x, float3 y) { return 2; }", "g(i, v4)",
     "float g(float x, float4 y)"),
    ("float g(float3 x) { return 1; } float g(float3x3 x) { return 2; }", "g(m33)", "float g(float3x3 x)"),
    ("float g(float4 x) { return 1; } float g(float2x2 x) { return 2; }", "g(m22)", "float g(float2x2 x)"),
]


@pytest.mark.parametrize("overloads, call, chosen", OVERLOADS)
def test_overload_ranking(overloads, call, chosen):
    e, _ = statement_expr(call, decls=overloads)
    assert isinstance(e, ir.Call) and e.func.signature() == chosen


def test_conversion_ranks_are_ordered():
    Rank = T.Rank
    assert Rank.EXACT < Rank.PROMOTION < Rank.CONVERSION < Rank.SPLAT < Rank.TRUNCATION
    f3, f4 = T.Vector(T.Kind.FLOAT, 3), T.Vector(T.Kind.FLOAT, 4)
    assert T.conversion_rank(T.HALF, T.FLOAT) is Rank.PROMOTION
    assert T.conversion_rank(T.INT, T.FLOAT) is Rank.CONVERSION
    assert T.conversion_rank(T.FLOAT, f3) is Rank.SPLAT
    assert T.conversion_rank(f4, f3) is Rank.TRUNCATION
    assert T.conversion_rank(f3, f4) is None


def test_default_arguments_fill_the_call():
    r = check_clean("float g(float x, float y = 2, int z = 3) { return x + y + z; } float f() { return g(1) + g(1, 5); }")
    first, second = nodes(function(r, "f").body, ir.Call)
    assert len(first.args) == 3 and first.args[1].type == T.FLOAT and first.args[1].operand.value == 2
    assert first.args[2] == ir.Const(T.INT, 3)
    assert len(second.args) == 3 and second.args[2] == ir.Const(T.INT, 3)


def test_prototype_then_definition():
    r = check_clean("float g(float x); float f() { return g(2); } float g(float x) { return x * 2; }")
    call = nodes(function(r, "f").body, ir.Call)[0]
    assert call.func.uid == function(r, "g").decl.uid
    assert len(function(r, "g").body.stmts) == 1


def test_prototype_allows_mutual_calls():
    r = check_clean("float h(float x); float g(float x) { return x > 0 ? h(x - 1) : 0; } "
                    "float h(float x) { return x; }")
    assert [f.decl.name for f in r.module.functions] == ["h", "g"]


def test_out_and_inout_arguments():
    r = check_clean("void g(inout float a, out float2 b) { a += 1; b = a; } "
                    "float f() { float x = 1; float4 y = 0; g(x, y.zw); return x + y.w; }")
    call = nodes(function(r, "f").body, ir.Call)[0]
    assert [p.direction for p in call.func.params] == ["inout", "out"]
    assert isinstance(call.args[0], ir.VarRef) and isinstance(call.args[1], ir.Swizzle)


def test_out_argument_of_an_intrinsic():
    r = check_clean("float f(float3 v) { float3 s, c; sincos(v, s, c); float ip; float fr = modf(2.5, ip); return s.x + fr; }")
    calls = nodes(function(r, "f").body, ir.IntrinsicCall)
    assert calls[0].resolved.directions == ("in", "out", "out") and calls[0].type == T.VOID


def test_overloads_by_parameter_count():
    e, _ = statement_expr("g(a, a)", decls="float g(float x) { return x; } float2 g(float x, float y) { return 0; }")
    assert str(e.type) == "float2"


# ---------------------------------------------------------------------------------------------
# Statements and scopes


def test_for_variable_lives_after_the_loop():
    r = check_clean("float f() { for (int i = 0; i < 3; i++) {} return i; }")
    body = function(r, "f").body
    loop = nodes(body, ir.For)[0]
    ret = nodes(body, ir.Return)[0]
    assert ret.value.operand.var.uid == loop.init[0].var.uid


def test_second_for_with_the_same_variable_warns():
    src = "float f() { for (int i = 0; i < 2; i++) {} for (int i = 0; i < 3; i++) {} return i; }"
    assert diags(src) == (
        "t.fx:1:53: warning: 'i' is declared again; the most recent declaration is used [loop-variable]\n"
        "float f() { for (int i = 0; i < 2; i++) {} for (int i = 0; i < 3; i++) {} return i; }\n"
        "                                                    ^~~~~\n"
        "t.fx:1:22: note: the earlier declaration is here\n"
        "float f() { for (int i = 0; i < 2; i++) {} for (int i = 0; i < 3; i++) {} return i; }\n"
        "                     ^~~~~\n")
    r = check_ok(src)
    loops = nodes(function(r, "f").body, ir.For)
    ret = nodes(function(r, "f").body, ir.Return)[0]
    assert ret.value.operand.var.uid == loops[1].init[0].var.uid


def test_block_scopes_shadow():
    r = check_clean("float f() { float x = 1; { int x = 2; x += 1; } return x; }")
    ret = nodes(function(r, "f").body, ir.Return)[0]
    assert ret.value.type == T.FLOAT


def test_static_local_is_a_global_of_its_function():
    r = check_clean("float f() { static float k = 1; k += 1; return k; }")
    assert nodes(function(r, "f").body, ir.Local) == []
    (g,) = r.module.globals
    assert (g.var.name, g.var.storage, g.function, g.value) == ("k", "static", "f", 1.0)
    ret = nodes(function(r, "f").body, ir.Return)[0]
    assert ret.value.var.uid == g.var.uid and r.effect.parameters == ()


def test_static_local_without_initialiser_is_zero():
    r = check_clean("struct S { float2 a; bool b; }; float f() { static S s; static int3 i[2]; return s.a.x + i[1].z; }")
    s, i = r.module.globals
    assert s.value == ((0.0, 0.0), False) and s.init == ir.Const(s.var.type, s.value)
    assert i.value == ((0, 0, 0), (0, 0, 0))


def test_static_global_without_initialiser_is_zero():
    """Zero, as a static local is: GLSL would leave the global undefined."""
    r = check_clean("static float3 Accum; static float2x2 M[2]; static float4 Given = 1; float f() { return Accum.x; }")
    accum, m, given = r.module.globals
    assert accum.value == (0.0, 0.0, 0.0) and accum.init == ir.Const(accum.var.type, accum.value)
    assert m.value == (((0.0, 0.0), (0.0, 0.0)),) * 2
    assert given.value == (1.0, 1.0, 1.0, 1.0)


def test_static_local_keeps_the_global_of_its_name():
    r = check_clean("float n = 1; float f() { static float n = 2; return n; } float g() { return n; }")
    glob, local = r.module.globals
    assert local.function == "f" and r.module.globals_by_name == {"n": glob.var}
    assert nodes(function(r, "g").body, ir.Return)[0].value.var.uid == glob.var.uid
    assert nodes(function(r, "f").body, ir.Return)[0].value.var.uid == local.var.uid
    assert [p.name for p in r.effect.parameters] == ["n"]


def test_static_local_initialiser_may_read_parameters_globals_and_constants():
    r = check_clean("float P = 3; static float G = 2; float h() { return P; } "
                    "float f() { const float k = 4; static float a = P * G + h(); static float b = k * 2; "
                    "static float c = a; return a + b + c; }")
    a, b, c = r.module.globals[2:]
    assert a.value is None and isinstance(a.init, ir.Binary)
    assert b.init == ir.Const(T.FLOAT, 8.0) and b.value == 8.0
    assert c.init.var.uid == a.var.uid


def test_const_local_sizes_an_array():
    r = check_clean("float f() { const int n = 3; float a[n] = {1, 2, 3}; return a[n - 1]; }")
    locals_ = nodes(function(r, "f").body, ir.Local)
    assert locals_[0].var.storage == "const" and str(locals_[1].var.type) == "float[3]"


def test_static_global_may_be_written():
    r = check_clean("static float counter = 0; void f() { counter += 1; }")
    assert r.module.globals[0].var.storage == "static" and r.effect.parameters == ()


def test_loops_switch_and_attributes():
    r = check_clean("float f(int n) { int s = 0; [unroll] for (int i = 0; i < 4; i++) { if (i == n) continue; "
                    "s += i; } while (s > 10) s -= 1; do { s++; } while (s < 3); switch (n) { case 0: s = 1; break; "
                    "case 1: case 2: s = 2; break; default: s = 3; } return s; }")
    body = function(r, "f").body
    assert nodes(body, ir.For)[0].attributes == ("unroll",)
    assert [c.value for c in nodes(body, ir.Switch)[0].cases] == [0, 1, 2, None]


def test_if_on_a_float_tests_it_as_bool():
    r = check_clean("float f(float x) { if (x) return 1; return 0; }")
    cond = nodes(function(r, "f").body, ir.If)[0].cond
    assert cond.type == T.BOOL and isinstance(cond, ir.Convert)


def test_discard_counts_as_a_return():
    check_clean("float4 f(float x) { if (x < 0) discard; else return 1; discard; }")


def test_array_sized_by_its_initialiser():
    r = check_clean("static const float w[] = {0.25, 0.5, 0.25}; float f() { return w[1]; }")
    assert str(r.module.globals[0].var.type) == "float[3]"


def test_arrays_of_structs_and_nested_members():
    r = check_clean("struct L { float3 dir; float4 col; }; struct S { L l[2]; }; S s; "
                    "float4 f() { return s.l[1].col * s.l[0].dir.x; }")
    assert str(r.effect.parameter("s").type) == "S"


def test_typedef_and_cbuffer_members():
    r = check_clean("typedef float3 vec3; cbuffer CB { vec3 dir; float k; }; float f() { return dir.x * k; }")
    assert [str(p.type) for p in r.effect.parameters] == ["float3", "float"]


def test_pack_matrix_and_major_modifiers():
    r = check_clean("#pragma pack_matrix(row_major)\nfloat4x4 M; column_major float4x4 N; row_major float3x3 R;")
    assert [g.var.row_major for g in r.module.globals] == [True, False, True]


def test_swizzle_written_through_out_parameter():
    check_clean("void g(out float2 r) { r = 1; } float f() { float4 v = 0; g(v.zw); return v.w; }")


def test_matrix_element_assignment():
    r = check_clean("float4x4 f() { float4x4 m = 0; m._m00_m11 = 1; m[3] = float4(1, 2, 3, 4); m[2][1] = 5; return m; }")
    assigns = nodes(function(r, "f").body, ir.Assign)
    assert [str(a.type) for a in assigns] == ["float2", "float4", "float"]


def test_string_parameter():
    assert parameter_value('string Name = "hello"; float f() { return 0; }', "Name") == "hello"


# ---------------------------------------------------------------------------------------------
# Constant folding


FOLDED = [
    ("static const int N = 4; float arr[N * 2];", "arr", None),
    ("static const int q = -7 / 2; int p = q;", "p", -3),             # C division truncates toward zero
    ("static const int r = -7 % 2; int p = r;", "p", -1),             # and % takes the dividend's sign
    ("int p = 7 % -3;", "p", 1),
    ("int p = -8 >> 1;", "p", -4),
    ("uint p = 7u / 2;", "p", 3),
    ("int p = 0x7FFFFFFF + 1;", "p", -2147483648),                    # 32-bit wrap-around
    ("float p = 1 / 2;", "p", 0.0),                                   # integer division, then converted
    ("float p = 1.0 / 2;", "p", 0.5),
    ("int p = 2.9;", "p", 2), ("int p = -2.9;", "p", -2),           # float to int truncates
    ("bool p = 3;", "p", True),
    ("float3 p = {1, 2, 3};", "p", (1.0, 2.0, 3.0)),
    ("float4 p = 2;", "p", (2.0, 2.0, 2.0, 2.0)),
    ("float2x2 p = {1, 2, 3, 4};", "p", ((1.0, 2.0), (3.0, 4.0))),
    ("float2x2 p = float2x2(float4(1, 2, 3, 4));", "p", ((1.0, 2.0), (3.0, 4.0))),
    ("struct S { float a; int b; }; S p = {1.5, 2};", "p", (1.5, 2)),
    ("float p[3] = {1, 2, 3};", "p", (1.0, 2.0, 3.0)),
    ("static const float3 c = float3(1, 2, 3); float p = c.z * 2;", "p", 6.0),
    ("static const float4x4 m = 2; float p = m._m33 + m[1][0];", "p", 4.0),
    ("float p = true ? 4 : 5;", "p", 4.0),
    ("float2 p = float2(1, 2).yx;", "p", (2.0, 1.0)),
    ("uint p = 0xFFFFFFFF;", "p", 4294967295),
    ("int p = (int)3.99 + (int)-1.5;", "p", 2),
]


@pytest.mark.parametrize("src, name, expected", FOLDED)
def test_folded_initial_value(src, name, expected):
    r = check_clean(src)
    p = r.effect.parameter(name)
    if expected is None:
        assert str(p.type) == "float[8]"
    else:
        assert p.value == expected and type(p.value) is type(expected)


def test_annotation_values_are_folded():
    r = check_clean('float k < float UIMin = 0.5 * 2; int n = -7 / 2; string UIName = "K"; float3 d = {1, 2, 3}; '
                    'bool hidden = !false; > = 1;')
    annos = {a.name: (a.type, a.value) for a in r.effect.parameter("k").annotations}
    assert annos == {"UIMin": ("float", 1.0), "n": ("int", -3), "UIName": ("string", "K"),
                     "d": ("float3", (1.0, 2.0, 3.0)), "hidden": ("bool", True)}


def test_parameter_without_initialiser_has_no_value():
    assert parameter_value("float4x4 World : WORLD;", "World") is None


def test_static_const_used_in_annotation():
    r = check_clean("static const float Max = 8; float k < float UIMax = Max * 2; > = 1;")
    assert r.effect.parameter("k").annotation("uimax").value == 16.0


# ---------------------------------------------------------------------------------------------
# The effect model


def test_parameters_with_semantics_and_annotations():
    r = check_clean('float4x4 WVP : WorldViewProjection < string UIWidget = "None"; >; '
                    'float3 LightDir : Direction < string Object = "DirectionalLight0"; > = {0, -1, 0}; '
                    'static float hidden = 1; const float Scale = 2;')
    names = [p.name for p in r.effect.parameters]
    assert names == ["WVP", "LightDir"]
    wvp, light = r.effect.parameters
    assert wvp.semantic == "WorldViewProjection" and wvp.annotation("UIWidget").value == "None"
    assert light.value == (0.0, -1.0, 0.0) and light.annotation("object").value == "DirectionalLight0"


def test_sampler_states_resolved_to_d3d_values():
    r = check_clean("texture tx < string ResourceName = \"a.png\"; >; sampler2D s = sampler_state { Texture = <tx>; "
                    "MinFilter = Linear; MagFilter = Point; MipFilter = None; AddressU = Clamp; AddressV = Mirror; "
                    "BorderColor = 0xff00ff00; MaxAnisotropy = 4; MipMapLodBias = -0.5; };")
    s = r.effect.parameter("s")
    assert s.states == (
        StateAssignment("Texture", None, Ref("tx"), "<tx>"), StateAssignment("MinFilter", None, 2, "Linear"),
        StateAssignment("MagFilter", None, 1, "Point"), StateAssignment("MipFilter", None, 0, "None"),
        StateAssignment("AddressU", None, 3, "Clamp"), StateAssignment("AddressV", None, 2, "Mirror"),
        StateAssignment("BorderColor", None, 0xFF00FF00, "0xFF00FF00"),
        StateAssignment("MaxAnisotropy", None, 4, "4"), StateAssignment("MipMapLodBias", None, -0.5, "-0.5"))
    assert r.effect.parameter("tx").annotation("ResourceName").value == "a.png"


def test_sampler_state_names_and_values_any_case():
    r = check_clean("texture tx; sampler s = sampler_state { texture = <tx>; minfilter = LINEAR; ADDRESSU = D3DTADDRESS_WRAP; };")
    assert [(a.name, a.value) for a in r.effect.parameter("s").states] == [
        ("Texture", Ref("tx")), ("MinFilter", 2), ("AddressU", 1)]


def test_pass_states_and_shader_bindings():
    r = check_clean(technique(PASS_3_0 + " CullMode = CCW; ZEnable = true; AlphaBlendEnable = false; "
                              "SrcBlend = SrcAlpha; DestBlend = InvSrcAlpha; ColorWriteEnable = Red|Green; ZFunc = LessEqual;"))
    (t,) = r.effect.techniques
    (p,) = t.passes
    assert p.shaders == (ShaderBinding("vs", "vs_3_0", "VS", ()), ShaderBinding("ps", "ps_3_0", "PS", ()))
    assert [(s.name, s.value, s.text) for s in p.states] == [
        ("CullMode", 3, "CCW"), ("ZEnable", True, "true"), ("AlphaBlendEnable", False, "false"),
        ("SrcBlend", 5, "SrcAlpha"), ("DestBlend", 6, "InvSrcAlpha"), ("ColorWriteEnable", 3, "Red|Green"),
        ("ZFunc", 4, "LessEqual")]


def test_compile_arguments_bound_to_uniform_parameters():
    r = check_clean("float4x4 WVP; float4 Tint = {1, 0, 0, 1};\n"
                    "float4 VS(float4 p : POSITION, uniform float k, uniform float4x4 M) : POSITION { return mul(p, M) * k; }\n"
                    "float4 PS(uniform float4 c, uniform int mode) : COLOR { return c * mode; }\n"
                    "technique T { pass P { VertexShader = compile vs_3_0 VS(2 * 0.5, WVP); "
                    "PixelShader = compile ps_2_0 PS(Tint, 3); } }")
    p = r.effect.techniques[0].passes[0]
    assert p.shader("vs") == ShaderBinding("vs", "vs_3_0", "VS", (1.0, Ref("WVP")))
    assert p.shader("ps") == ShaderBinding("ps", "ps_2_0", "PS", (Ref("Tint"), 3))


def test_compile_argument_computed_from_parameters_is_a_preshader():
    r = check_clean("float passnumber; int npasses = 4; static const float Half = 0.5;\n"
                    "float4 VS(float4 p : POSITION, uniform float t) : POSITION { return p * t; }\n"
                    "float4 PS() : COLOR { return 1; }\n"
                    "technique T { pass P { VertexShader = compile vs_2_0 VS(passnumber / (npasses - 1.0) + Half); "
                    "PixelShader = compile ps_2_0 PS(); } }")
    (arg,) = r.effect.techniques[0].passes[0].shader("vs").args
    assert isinstance(arg, Preshader) and arg.text == "passnumber / (npasses - 1.0) + Half"
    assert arg.expr.type == T.FLOAT


def test_shader_variables_and_shader_arrays():
    r = check_clean("float4 VS(float4 p : POSITION, uniform float k) : POSITION { return p * k; }\n"
                    "float4 PS() : COLOR { return 1; }\n"
                    "VertexShader vsArr[2] = { compile vs_3_0 VS(1), compile vs_3_0 VS(2) };\n"
                    "PixelShader ps = compile ps_3_0 PS();\n"
                    "technique T { pass P { VertexShader = (vsArr[1]); PixelShader = (ps); } }")
    p = r.effect.techniques[0].passes[0]
    assert p.shader("vs").args == (2.0,) and p.shader("ps").profile == "ps_3_0"


def test_technique_and_pass_names_and_annotations():
    r = check_clean(VS_PS + 'technique Main < string Desc = "main"; > { pass One { ' + PASS_3_0 + ' } pass { '
                    + PASS_3_0 + ' } }\ntechnique { pass { ' + PASS_3_0 + ' } }')
    assert [t.name for t in r.effect.techniques] == ["Main", "technique1"]
    assert [p.name for p in r.effect.techniques[0].passes] == ["One", "pass1"]
    assert r.effect.techniques[0].annotations[0].value == "main"


def test_script_annotations_are_parsed():
    r = check_clean('float Script : STANDARDSGLOBAL < string ScriptClass = "scene"; string Script = "Technique=Main;"; > = 0.8;\n'
                    + VS_PS + 'texture RT : RENDERCOLORTARGET;\n'
                    'technique Main < string Script = "RenderColorTarget0=RT; Pass=P0;"; > { pass P0 < string Script = '
                    '"Clear=Color; Draw=Geometry;"; > { ' + PASS_3_0 + ' } }')
    assert r.effect.script == (ScriptCommand("Technique", None, "Main"),)
    t = r.effect.techniques[0]
    assert t.script == (ScriptCommand("RenderColorTarget", 0, "RT"), ScriptCommand("Pass", None, "P0"))
    assert t.passes[0].script == (ScriptCommand("Clear", None, "Color"), ScriptCommand("Draw", None, "Geometry"))


def test_entry_point_with_out_parameters_and_system_values():
    check_clean("float4x4 WVP;\n"
                "void VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float4 oP : POSITION, out float2 oUV : TEXCOORD0)"
                " { oP = mul(p, WVP); oUV = uv; }\n"
                "struct PO { float4 c0 : COLOR0; float4 c1 : COLOR1; float d : DEPTH; };\n"
                "PO PS(float2 uv : TEXCOORD0, float2 vp : VPOS, float face : VFACE) { PO o; o.c0 = uv.xyxy; "
                "o.c1 = vp.xyxy * face; o.d = 0.5; return o; }\n"
                "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }")


def test_entry_points_matched_by_semantic_through_structs():
    r = check_clean("struct V2P { float4 pos : POSITION; float2 uv : TEXCOORD0; float4 col : COLOR0; };\n"
                    "V2P VS(float4 p : POSITION, float2 uv : TEXCOORD0) { V2P o; o.pos = p; o.uv = uv; o.col = 1; return o; }\n"
                    "float4 PS(float4 c : COLOR0, float2 t : TEXCOORD0) : COLOR { return c * t.x; }\n"
                    "technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }")
    assert r.effect.techniques[0].passes[0].shader("vs").profile == "vs_2_0"


def test_tex2dlod_in_a_vertex_shader():
    check_clean("sampler2D s; float4 VS(float4 p : POSITION, inout float2 uv : TEXCOORD0) : POSITION "
                "{ return p + tex2Dlod(s, float4(p.xy, 0, 0)); }\n"
                "float4 PS(float2 uv : TEXCOORD0) : COLOR { return tex2D(s, uv); }\n"
                "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }")


def test_pixel_stage_intrinsics_in_a_pixel_shader_helper():
    check_clean("float4 VS(float4 p : POSITION, inout float2 uv : TEXCOORD0) : POSITION { return p; }\n"
                "sampler2D s; float4 shade(float2 uv) { clip(uv.x); return tex2D(s, uv) + ddx(uv.x) + fwidth(uv.y); }\n"
                "float4 PS(float2 uv : TEXCOORD0) : COLOR { return shade(uv); }\n"
                "technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }")


def test_dx10_technique_with_state_objects():
    r = check_clean(
        "BlendState NoBlend { BlendEnable[0] = FALSE; SrcBlend = ONE; DestBlend = ZERO; };\n"
        "DepthStencilState DS { DepthEnable = TRUE; DepthWriteMask = ALL; DepthFunc = LESS_EQUAL; };\n"
        "RasterizerState RS { CullMode = BACK; FillMode = SOLID; };\n"
        "Texture2D tex; SamplerState ss { Filter = MIN_MAG_MIP_LINEAR; AddressU = WRAP; AddressV = CLAMP; };\n"
        "struct VI { float4 p : POSITION; float2 uv : TEXCOORD0; };\n"
        "struct VO { float4 p : SV_Position; float2 uv : TEXCOORD0; };\n"
        "VO VS(VI i) { VO o; o.p = i.p; o.uv = i.uv; return o; }\n"
        "float4 PS(VO i) : SV_Target { return tex.Sample(ss, i.uv); }\n"
        "technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(NULL); "
        "SetPixelShader(CompileShader(ps_4_0, PS())); SetBlendState(NoBlend, float4(0, 0, 0, 0), 0xFFFFFFFF); "
        "SetDepthStencilState(DS, 0); SetRasterizerState(RS); } }")
    e = r.effect
    assert [(s.name, s.index, s.value) for s in e.parameter("NoBlend").states] == [
        ("BlendEnable", 0, False), ("SrcBlend", None, 2), ("DestBlend", None, 1)]
    assert [(s.name, s.value) for s in e.parameter("DS").states] == [
        ("DepthEnable", True), ("DepthWriteMask", 1), ("DepthFunc", 4)]
    assert [(s.name, s.value) for s in e.parameter("RS").states] == [("CullMode", 3), ("FillMode", 3)]
    assert [(s.name, s.value) for s in e.parameter("ss").states] == [("Filter", 0x15), ("AddressU", 1), ("AddressV", 3)]
    p = e.techniques[0].passes[0]
    assert p.shaders == (ShaderBinding("vs", "vs_4_0", "VS", ()), ShaderBinding("ps", "ps_4_0", "PS", ()))
    assert [(s.name, s.value) for s in p.states] == [
        ("BlendState", (Ref("NoBlend"), (0.0, 0.0, 0.0, 0.0), 0xFFFFFFFF)), ("DepthStencilState", (Ref("DS"), 0)),
        ("RasterizerState", (Ref("RS"),))]


def test_dx10_shader_variable_compiled_with_compileshader():
    r = check_clean("float4 VS(float4 p : POSITION) : SV_Position { return p; }\n"
                    "float4 PS() : SV_Target { return 1; }\n"
                    "VertexShader vs = CompileShader(vs_4_0, VS());\n"
                    "technique10 T { pass P { SetVertexShader(vs); SetPixelShader(CompileShader(ps_4_0, PS())); } }")
    assert r.effect.techniques[0].passes[0].shader("vs") == ShaderBinding("vs", "vs_4_0", "VS", ())


def test_technique11_with_system_values():
    check_clean("float4 VS(float4 p : POSITION, uint id : SV_VertexID) : SV_Position { return p + id; }\n"
                "float4 PS(float4 pos : SV_Position, bool ff : SV_IsFrontFace) : SV_Target { return ff; }\n"
                "technique11 T { pass P { SetVertexShader(CompileShader(vs_5_0, VS())); "
                "SetPixelShader(CompileShader(ps_5_0, PS())); } }")


def test_shader_model_4_user_semantics():
    check_clean("struct V2P { float4 p : SV_Position; float3 wn : NORMAL; float2 uv : MYUV; };\n"
                "V2P VS(float4 p : POSITION, float3 n : NORMAL) { V2P o; o.p = p; o.wn = n; o.uv = 0; return o; }\n"
                "float4 PS(V2P i) : SV_Target { return float4(i.wn, i.uv.x); }\n"
                "technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); "
                "SetPixelShader(CompileShader(ps_4_0, PS())); } }")


def test_geometry_shader_stage():
    r = check_clean(
        "struct V { float4 p : SV_Position; };\nstruct G { float4 p : SV_Position; float2 uv : TEXCOORD0; };\n"
        "V VS(float4 p : POSITION) { V o; o.p = p; return o; }\n"
        "[maxvertexcount(3)] void GS(triangle V i[3], inout TriangleStream<G> s) { for (int k = 0; k < 3; k++) "
        "{ G g; g.p = i[k].p; g.uv = 0; s.Append(g); } s.RestartStrip(); }\n"
        "float4 PS(G i) : SV_Target { return i.uv.xyxy; }\n"
        "technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); "
        "SetGeometryShader(CompileShader(gs_4_0, GS())); SetPixelShader(CompileShader(ps_4_0, PS())); } }")
    assert [s.stage for s in r.effect.techniques[0].passes[0].shaders] == ["vs", "gs", "ps"]


TEXTURE_METHODS = [
    ("Texture2D t; SamplerState s;", "t.Sample(s, v2)", "float4"),
    ("Texture2D t; SamplerState s;", "t.Sample(s, v2, int2(1, 0))", "float4"),
    ("Texture2D<float> t; SamplerState s;", "t.Sample(s, v2)", "float"),
    ("Texture2D<int2> t;", "t.Load(i3)", "int2"),
    ("Texture2D t; SamplerState s;", "t.SampleLevel(s, v2, 0)", "float4"),
    ("Texture2D t; SamplerState s;", "t.SampleBias(s, v2, 0.5)", "float4"),
    ("Texture2D t; SamplerState s;", "t.SampleGrad(s, v2, v2, v2)", "float4"),
    ("Texture2D t; SamplerComparisonState c;", "t.SampleCmp(c, v2, 0.5)", "float"),
    ("Texture2D t; SamplerComparisonState c;", "t.SampleCmpLevelZero(c, v2, 0.5)", "float"),
    ("Texture2D t;", "t.Load(i3)", "float4"),
    ("Texture2D t;", "t.Load(i3, int2(1, 1))", "float4"),
    ("Texture3D t; SamplerState s;", "t.Sample(s, v3)", "float4"),
    ("TextureCube t; SamplerState s;", "t.SampleLevel(s, v3, 2)", "float4"),
    ("Texture1D t; SamplerState s;", "t.Sample(s, a)", "float4"),
    ("Texture2DArray t; SamplerState s;", "t.Sample(s, v3)", "float4"),
    ("Texture2D<uint> t; SamplerState s;", "t.Gather(s, v2)", "uint4"),
    ("Texture2D t;", "t.GetDimensions(u, u)", "void"),
    ("Texture2D t;", "t.GetDimensions(0, u, u, u)", "void"),
    ("Texture3D t;", "t.GetDimensions(u, u, u)", "void"),
    ("Texture2DMS<float4, 4> t;", "t.Load(i2, i)", "float4"),
    ("Texture2DMS<float2, 4> t;", "t.Load(i2, i, int2(1, 0))", "float2"),
    # resource indexing: the Load of the same texel (tests/test_resource_indexing.py)
    ("Texture2D<int2> t;", "t[i2]", "int2"),
    ("Texture3D<uint> t;", "t.mips[u][u3]", "uint"),
    ("Texture2DMS<float, 2> t;", "t.sample[i][i2]", "float"),
]


@pytest.mark.parametrize("decls, call, expected", TEXTURE_METHODS)
def test_texture_method(decls, call, expected):
    e, _ = statement_expr(call, decls=decls)
    assert isinstance(e, ir.MethodCall) and str(e.type) == expected


def test_texture_methods_in_a_dx10_pixel_shader():
    check_clean("Texture2D t; SamplerState s;\n"
                "float4 VS(float4 p : POSITION) : SV_Position { return p; }\n"
                "float4 PS(float4 pos : SV_Position) : SV_Target { uint w, h; t.GetDimensions(w, h); "
                "return t.Sample(s, pos.xy / float2(w, h)) + t.SampleLevel(s, pos.xy, 0) + t.Load(int3(pos.xy, 0)); }\n"
                "technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); "
                "SetPixelShader(CompileShader(ps_4_0, PS())); } }")


def test_local_resource_variables():
    """HLSL takes a local texture or sampler that stands for a global (lowering resolves it:
    fxc/lower/resources.py); its methods read through it."""
    r = check_clean("Texture2D g; SamplerState gs;\n"
                    "float4 f(float2 uv) { Texture2D t = g; SamplerState s; s = gs; return t.Sample(s, uv); }")
    body = function(r, "f").body.stmts
    assert [type(x).__name__ for x in body] == ["Local", "Local", "ExprStmt", "Return"]
    assert str(body[0].var.type) == "Texture2D" and body[0].var.storage == "local"
    assert isinstance(body[3].value, ir.MethodCall) and body[3].value.obj.var is body[0].var


def test_samplelevel_in_a_dx10_vertex_shader():
    check_clean("Texture2D t; SamplerState s;\n"
                "float4 VS(float4 p : POSITION) : SV_Position { return p + t.SampleLevel(s, p.xy, 0); }\n"
                "float4 PS() : SV_Target { return 1; }\n"
                "technique10 T { pass P { SetVertexShader(CompileShader(vs_4_0, VS())); "
                "SetPixelShader(CompileShader(ps_4_0, PS())); } }")


# ---------------------------------------------------------------------------------------------
# Every demo effect checks without a single diagnostic.

DEMOS = sorted(glob.glob(os.path.join(EFFECTS, "*.fx")))


@pytest.mark.parametrize("path", DEMOS, ids=[os.path.basename(p) for p in DEMOS])
def test_demo_effect_checks_clean(path):
    r = check_file(path)
    assert not r.diags.items, "".join(str(d) for d in r.diags)
    assert r.effect.techniques
    for t in r.effect.techniques:
        for p in t.passes:
            assert p.shader("vs") is not None and p.shader("ps") is not None, (t.name, p.name)


def test_there_are_demo_effects():
    assert len(DEMOS) >= 19


# ---------------------------------------------------------------------------------------------
# Classes, interfaces and member functions.

CLASSES = """
interface ILight { float3 Shade(float3 n); };
class DirLight : ILight { float3 dir; float3 color; float3 Shade(float3 n) { return color * saturate(dot(n, dir)); } };
class Ambient : ILight { float3 color; float3 Shade(float3 n) { return color; } };
class Black : ILight { float3 Shade(float3 n) { return 0; } };
struct Counter { float v; void Add(float x) { v += x; } void AddTwice(float x) { Add(x); this.Add(x); }
                 float Get() { return v; } float Get(float k) { return v * k; } };
DirLight g_sun; Ambient g_sky; Black g_black;
ILight g_light;
ILight g_default = g_sky;
void VS(float4 p : POSITION, out float4 o : SV_Position, out float3 n : NORMAL) { o = p; n = 0; }
float4 PS(float3 n : NORMAL) : SV_Target { return float4(g_light.Shade(n) + g_default.Shade(n), 1); }
float4 PS2() : SV_Target { Counter c; c.v = 1; c.AddTwice(2); return c.Get() + c.Get(2); }
technique11 T {
    pass Sun { SetVertexShader(CompileShader(vs_5_0, VS())); SetPixelShader(BindInterfaces(CompileShader(ps_5_0, PS()), g_sun)); }
    pass None { SetVertexShader(CompileShader(vs_5_0, VS())); SetPixelShader(BindInterfaces(CompileShader(ps_5_0, PS()), g_black)); }
    pass Counter { SetVertexShader(CompileShader(vs_5_0, VS())); SetPixelShader(CompileShader(ps_5_0, PS2())); }
}
"""


def test_methods_take_the_object_first_in_or_inout():
    r = check_clean(CLASSES)
    get, get_k = [f for f in r.module.functions if f.decl.name == "Counter_Get"]
    assert [(p.name, p.direction) for p in get.decl.params] == [("this", "in")]
    assert [p.name for p in get_k.decl.params] == ["this", "k"]
    add, twice = function(r, "Counter_Add"), function(r, "Counter_AddTwice")
    assert add.decl.params[0].direction == "inout"
    assert twice.decl.params[0].direction == "inout"  # writes through Add
    assert function(r, "DirLight_Shade").decl.params[0].direction == "in"
    assert [p.name for p in function(r, "Black_Shade").decl.params] == ["n"]  # no fields, no object
    # a field named bare inside a method reads this.field
    shade = function(r, "DirLight_Shade")
    refs = [n for n in nodes(shade.body, ir.FieldRef)]
    assert {(n.field, n.base.var.name) for n in refs} == {("color", "this"), ("dir", "this")}
    # c.AddTwice(2): a call of the method with c as its first argument
    calls = [n for n in nodes(function(r, "PS2").body, ir.Call)]
    assert [(c.func.name, c.args[0].var.name) for c in calls] == [
        ("Counter_AddTwice", "c"), ("Counter_Get", "c"), ("Counter_Get", "c")]


def test_interface_instances_are_linked_per_pass():
    r = check_clean(CLASSES)
    calls = nodes(function(r, "PS").body, ir.InterfaceCall)
    assert [(c.obj.var.name, c.name) for c in calls] == [("g_light", "Shade"), ("g_default", "Shade")]
    passes = {p.name: p for p in r.effect.techniques[0].passes}
    assert passes["Sun"].shader("ps").interfaces == (("g_light", "g_sun"), ("g_default", "g_sky"))
    assert passes["None"].shader("ps").interfaces == (("g_light", "g_black"), ("g_default", "g_sky"))
    assert passes["Counter"].shader("ps").interfaces == ()
    # interface instances are no effect parameters; class instances are
    assert r.effect.parameter("g_light") is None and r.effect.parameter("g_sun") is not None


def test_method_default_arguments_and_out_parameters():
    r = check_clean("struct S { float v; float Get(float k = 2) { return v * k; }\n"
                    "           void Split(out float a, inout float b) { a = v; b += v; } };\n"
                    "float f() { S s = (S)1; float a, b = 1; s.Split(a, b); return s.Get() + s.Get(3) + a + b; }")
    calls = nodes(function(r, "f").body, ir.Call)
    assert [(c.func.name, len(c.args)) for c in calls] == [("S_Split", 3), ("S_Get", 2), ("S_Get", 2)]
    assert [p.direction for p in function(r, "S_Split").decl.params] == ["in", "out", "inout"]
    from fxc.semantic.fold import fold
    assert calls[1].args[1].type == T.FLOAT and fold(calls[1].args[1], {}) == 2.0  # the default value
