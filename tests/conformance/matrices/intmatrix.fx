// Integer and bool matrices: construction, rows and elements, component-wise operators with C's
// integer division and remainder, comparisons (of float matrices too), logic, conversions to and
// from float matrices, mul, intrinsics, function parameters, uniforms.
// Microsoft: intRxC, uintRxC and boolRxC are matrices like floatRxC (R rows of C components,
// initializers fill row by row, M[i] is row i); operators on matrices work per component; a
// comparison yields a bool of the operands' shape; a bool converts to 0 or 1; a float converts to
// an int by truncation towards zero; `/` and `%` on signed integers truncate (C semantics);
// mul(x, y) is the matrix product with x a row vector and y a column vector, for int types too;
// a narrower matrix type takes the top-left corner of a wider one.
#include "../conformance.fxh"

int2x2 IM = {1, -2, 3, 4};
int2x2 IB = {2, 3, -4, 5};
int3x3 IM33 = {1, 2, 3, 4, 5, 6, 7, 8, 9};
uint2x2 UM = {1, 2, 3, 8};
bool2x2 BM = {true, false, false, true};
float2x2 F22 = {1.7, -1.7, 2.5, -0.2};
float2x2 Z22 = {0, 1, 2, 0};
int I = 1;

float4 IntConstructor() : SV_Target { int2x3 m = int2x3(1, 2, 3, 4, 5, 6) * I; return float4(m[0][2], m[1][0], m._m01, m._23); }
technique IntConstructor < float4 Expected = {3, 4, 2, 6}; > { pass { PS4(IntConstructor); } }

float4 IntConstructorFromVectors() : SV_Target { int3 a = int3(1, 2, 3) * I; int2x3 m = int2x3(a, a * 2); return float4(m[1], m[0].z); }
technique IntConstructorFromVectors < float4 Expected = {2, 4, 6, 3}; > { pass { PS4(IntConstructorFromVectors); } }

float4 IntConstructorAcrossRows() : SV_Target { int2x2 m = int2x2(int4(5, 6, 7, 8) * I); int3 t = int3(1, 2, 3) * I; int2x2 n = int2x2(t, 9); return float4(m._11, m._22, n[0].y, n[1].x); }
technique IntConstructorAcrossRows < float4 Expected = {5, 8, 2, 3}; > { pass { PS4(IntConstructorAcrossRows); } }

float4 IntMatrixUniform() : SV_Target { return float4(IM[0], IM[1]); }
technique IntMatrixUniform < float4 Expected = {1, -2, 3, 4}; > { pass { PS4(IntMatrixUniform); } }

float4 UintAndBoolMatrixUniforms() : SV_Target { return float4(UM[1], BM[0]); }
technique UintAndBoolMatrixUniforms < float4 Expected = {3, 8, 1, 0}; > { pass { PS4(UintAndBoolMatrixUniforms); } }

float4 IntArithmetic() : SV_Target { int2x2 s = IM + IB; int2x2 p = IM * IB; int2x2 d = -IM; return float4(s[1], p[0].y, d[0].x); }
technique IntArithmetic < float4 Expected = {-1, 9, -6, -1}; > { pass { PS4(IntArithmetic); } }

float4 IntDivisionTruncates() : SV_Target { int2x2 m = int2x2(-7, 7, -8, 9) * I; int2x2 q = m / 2; int2x2 r = m % 3; return float4(q[0].x, q[1].y, r[0].x, r[1].x); }
technique IntDivisionTruncates < float4 Expected = {-3, 4, -1, -2}; > { pass { PS4(IntDivisionTruncates); } }

float4 UintDivisionAndShift() : SV_Target { uint2x2 q = UM / 2; uint2x2 s = UM >> 1; uint2x2 b = UM & 2; return float4(q[1], s[0].y, b[0].y); }
technique UintDivisionAndShift < float4 Expected = {1, 4, 1, 2}; > { pass { PS4(UintDivisionAndShift); } }

float4 IntCompare() : SV_Target { bool2x2 b = IM > int2x2(0, 0, 3, 3); bool2x2 e = IM == 3; return float4(b[0], e[1]); }
technique IntCompare < float4 Expected = {1, 0, 1, 0}; > { pass { PS4(IntCompare); } }

float4 BoolMatrixLogic() : SV_Target { bool2x2 a = IM > 0; bool2x2 n = !a; bool2x2 c = a && (IM < 4); return float4(n[0], c[1]); }
technique BoolMatrixLogic < float4 Expected = {0, 1, 1, 0}; > { pass { PS4(BoolMatrixLogic); } }

float4 FloatMatrixNot() : COLOR { bool2x2 n = !Z22; bool2x2 e = Z22 != 0; return float4(n[0], e[1]); }
technique FloatMatrixNot < float4 Expected = {1, 0, 1, 0}; > { pass { PS3(FloatMatrixNot); } }

float4 IntToFloatMatrix() : SV_Target { float2x2 f = (float2x2)IM * 0.5; float2x2 g = IM; return float4(f[1], g[0]); }
technique IntToFloatMatrix < float4 Expected = {1.5, 2, 1, -2}; > { pass { PS4(IntToFloatMatrix); } }

float4 FloatToIntMatrixTruncates() : SV_Target { int2x2 t = (int2x2)F22; return float4(t[0], t[1]); }
technique FloatToIntMatrixTruncates < float4 Expected = {1, -1, 2, 0}; > { pass { PS4(FloatToIntMatrixTruncates); } }

float4 BoolToFloatMatrix() : SV_Target { float2x2 h = (float2x2)(IM > 0); int2x2 k = BM; return float4(h[0], k[1]); }
technique BoolToFloatMatrix < float4 Expected = {1, 0, 0, 1}; > { pass { PS4(BoolToFloatMatrix); } }

float4 IntMatrixTruncateAndSplat() : SV_Target { int2x2 c = (int2x2)IM33; int2x2 z = 5 * I; return float4(c[1], z[0].y, c[0].y); }
technique IntMatrixTruncateAndSplat < float4 Expected = {4, 5, 5, 2}; > { pass { PS4(IntMatrixTruncateAndSplat); } }

float4 IntMatrixVector() : SV_Target { int4 v = (int4)IM; int2x2 m = (int2x2)(v * 2); return float4(v.yw, m[1]); }
technique IntMatrixVector < float4 Expected = {-2, 4, 6, 8}; > { pass { PS4(IntMatrixVector); } }

float4 IntMulVector() : SV_Target { return float4(mul(int2(1, 2) * I, IM), mul(IM, int2(1, 2) * I)); }
technique IntMulVector < float4 Expected = {7, 6, -3, 11}; > { pass { PS4(IntMulVector); } }

float4 IntMulMatrix() : SV_Target { int2x2 c = mul(IM, IB); return float4(c[0], c[1]); }
technique IntMulMatrix < float4 Expected = {10, -7, -10, 29}; > { pass { PS4(IntMulMatrix); } }

// mul of two int vectors is their dot product, an int (GLSL's dot takes only floats).
float4 IntMulVectorVector() : SV_Target { int d = mul(int3(1, -2, 3) * I, int3(4, 5, -6)); uint u = mul(uint2(3, 4) * I, uint2(5, 6)); return float4(d, u, 0, 1); }
technique IntMulVectorVector < float4 Expected = {-24, 39, 0, 1}; > { pass { PS4(IntMulVectorVector); } }

float4 IntMulScalar() : SV_Target { int2x2 a = mul(2 * I, IM); int2x2 b = mul(IM, -I); return float4(a[0], b[1]); }
technique IntMulScalar < float4 Expected = {2, -4, -3, -4}; > { pass { PS4(IntMulScalar); } }

int2x2 Twice(int2x2 m) { return m * 2; }
void SwapRows(inout int2x2 m) { m = int2x2(m[1], m[0]); }
float4 IntMatrixFunctions() : SV_Target { int2x2 m = Twice(IM); SwapRows(m); return float4(m[0], m[1]); }
technique IntMatrixFunctions < float4 Expected = {6, 8, 2, -4}; > { pass { PS4(IntMatrixFunctions); } }

float4 IntMatrixWrites() : SV_Target { int2x2 m = IM; m[0] = int2(9, 8); m._m11 = 7; m[1].x = 6; m._m00_m01 += int2(1, 1); m /= 2; return float4(m[0], m[1]); }
technique IntMatrixWrites < float4 Expected = {5, 4, 3, 3}; > { pass { PS4(IntMatrixWrites); } }

float4 IntMatrixIntrinsics() : SV_Target { int2x2 a = abs(IM); int2x2 t = transpose(IM); int2x2 x = max(IM, 2); return float4(a[0].y, t[0].y, x[0].y, all(IM) + any(IM > 3) * 2); }
technique IntMatrixIntrinsics < float4 Expected = {2, 3, 2, 3}; > { pass { PS4(IntMatrixIntrinsics); } }

float4 IntMatrixDynamicRow() : SV_Target { int r = I; int3x3 m = IM33; return float4(m[r], m[r + 1][r]); }
technique IntMatrixDynamicRow < float4 Expected = {4, 5, 6, 8}; > { pass { PS4(IntMatrixDynamicRow); } }

float4 IntMulAndProduct() : SV_Target { int2x2 c = mul(IM, IB); int2x2 p = IM * IB; return float4(c[0], p[1]); }
technique IntMulAndProduct < float4 Expected = {10, -7, -12, 20}; > { pass { PS4(IntMulAndProduct); } }

float4 IntMatrixSignClamp() : SV_Target { int2x2 s = sign(IM); int2x2 c = clamp(IM, -1, 2); return float4(s[0], c[1]); }
technique IntMatrixSignClamp < float4 Expected = {1, -1, 2, 2}; > { pass { PS4(IntMatrixSignClamp); } }

float4 MatrixBitCasts() : SV_Target { int2x2 b = asint(F22); bool2x2 n = isnan(F22); return float4(asfloat(b)[0], n[1]); }
technique MatrixBitCasts < float4 Expected = {1.7, -1.7, 0, 0}; > { pass { PS4(MatrixBitCasts); } }

// An initialiser list fills a struct's members component by component, in order, converting each
// component to its member's type (a nonzero int is true).
struct IntMatrixAndBool { int2x2 m; bool b; };
float4 IntMatrixMemberFromFlatList() : SV_Target { IntMatrixAndBool s = { IM[1], 1, 2 * I, 0 }; int2 w = int2(3, 4) * I; IntMatrixAndBool t = { -I, 5, w, 7 }; return float4(s.m[0].y, s.m[1].x, t.m[1].y, s.b + t.b * 2); }
technique IntMatrixMemberFromFlatList < float4 Expected = {4, 1, 4, 2}; > { pass { PS4(IntMatrixMemberFromFlatList); } }

// A compound assignment computes `m op x` in the operands' common type, then converts it back
// to m's type: a float result is truncated towards zero.
float4 IntMatrixCompoundWithFloat() : SV_Target { int2x2 m = IM; m *= 1.5; int2x2 n = IM; n += F22; return float4(m[0].y, m[1].x, n[0].x, n[1].y); }
technique IntMatrixCompoundWithFloat < float4 Expected = {-3, 4, 2, 3}; > { pass { PS4(IntMatrixCompoundWithFloat); } }

// An out / inout argument of another matrix type is converted in and back out.
void SetIntMatrix(out int2x2 m) { m = IM * 2; }
void NegateIntMatrix(inout int2x2 m) { m = -m; }
float4 IntMatrixOutArgumentConverted() : SV_Target { float2x2 f; SetIntMatrix(f); float2x2 g = F22; NegateIntMatrix(g); return float4(f[0].y, f[1].x, g[0].x, g[1].x); }
technique IntMatrixOutArgumentConverted < float4 Expected = {-4, 6, -1, -2}; > { pass { PS4(IntMatrixOutArgumentConverted); } }
