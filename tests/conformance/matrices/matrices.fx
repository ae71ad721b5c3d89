// Matrices: constructors, M[i] rows, element access, matrix swizzles, mul in every order and
// shape, component-wise operators, transpose, determinant, truncation.
// Microsoft: floatRxC has R rows and C columns; initializers fill row by row; M[i] is row i;
// _m<r><c> (zero-based) and _<r><c> (one-based) name elements and may be combined into a
// swizzle; mul(x, y) — "Multiplies x and y using matrix math. The inner dimension x-columns and
// y-rows must be equal" (a vector x is a row vector, a vector y a column vector); * on matrices
// multiplies component-wise.
#include "../conformance.fxh"

float2x3 M23 = {1, 2, 3, 4, 5, 6};
float3x2 B32 = {1, -1, 0, 2, 3, 1};
float2x2 A22 = {1, 2, 3, 4};
float3x3 M33 = {2, 0, 1, 1, 3, 2, 1, 1, 2};
float4x4 M44 = {1, 0, 2, 0, 0, 3, 0, 1, 4, 0, 1, 0, 0, 2, 0, 5};
float3x4 M34 = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
float One = 1;

float4 InitializerRows() : COLOR { return float4(M23[0].xy, M23[1].yz); }
technique InitializerRows < float4 Expected = {1, 2, 5, 6}; > { pass { PS3(InitializerRows); } }

float4 ConstructorFromScalars() : COLOR { float2x3 m = float2x3(1, 2, 3, 4, 5, 6) * One; return float4(m[0][2], m[1][0], m._m01, m._21); }
technique ConstructorFromScalars < float4 Expected = {3, 4, 2, 4}; > { pass { PS3(ConstructorFromScalars); } }

float4 ConstructorFromVectors() : COLOR { float3 a = float3(1, 2, 3) * One; float2x3 m = float2x3(a, a * 2); return float4(m[1], m[0].z); }
technique ConstructorFromVectors < float4 Expected = {2, 4, 6, 3}; > { pass { PS3(ConstructorFromVectors); } }

float4 ConstructorMixed() : COLOR { float2x2 m = float2x2(float2(1, 2) * One, 3, 4); return float4(m[0], m[1]); }
technique ConstructorMixed < float4 Expected = {1, 2, 3, 4}; > { pass { PS3(ConstructorMixed); } }

float4 ConstructorFromVector4() : COLOR { float2x2 m = float2x2(float4(5, 6, 7, 8) * One); return float4(m._11, m._12, m._21, m._22); }
technique ConstructorFromVector4 < float4 Expected = {5, 6, 7, 8}; > { pass { PS3(ConstructorFromVector4); } }

float4 ScalarToMatrix() : COLOR { float2x2 m = 3 * One; float3x3 n = (float3x3)0; return float4(m[0], m[1].x + n[2].z, 1); }
technique ScalarToMatrix < float4 Expected = {3, 3, 3, 1}; > { pass { PS3(ScalarToMatrix); } }

float4 RowAccess() : COLOR { return M44[2]; }
technique RowAccess < float4 Expected = {4, 0, 1, 0}; > { pass { PS3(RowAccess); } }

float4 ElementAccess() : COLOR { return float4(M34[0][3], M34[2][0], M34[1][1], M34[2][3]); }
technique ElementAccess < float4 Expected = {3, 8, 5, 11}; > { pass { PS3(ElementAccess); } }

float4 DynamicRowIndex() : COLOR { int r = (int)(One * 2); return M34[r] + M34[r - 2]; }
technique DynamicRowIndex < float4 Expected = {8, 10, 12, 14}; > { pass { PS3(DynamicRowIndex); } }

float4 ZeroBasedSwizzle() : COLOR { return M44._m00_m11_m22_m33; }
technique ZeroBasedSwizzle < float4 Expected = {1, 3, 1, 5}; > { pass { PS3(ZeroBasedSwizzle); } }

float4 OneBasedSwizzle() : COLOR { return M44._12_21_31_44; }
technique OneBasedSwizzle < float4 Expected = {0, 0, 4, 5}; > { pass { PS3(OneBasedSwizzle); } }

float4 SwizzleNonSquare() : COLOR { return float4(M34._m03_m23, M23._m12_m01); }
technique SwizzleNonSquare < float4 Expected = {3, 11, 6, 2}; > { pass { PS3(SwizzleNonSquare); } }

float4 WriteElement() : COLOR { float2x2 m = A22; m._m01 = 9; m[1][0] = 8; m._22 = 7; return float4(m[0], m[1]); }
technique WriteElement < float4 Expected = {1, 9, 8, 7}; > { pass { PS3(WriteElement); } }

float4 WriteRow() : COLOR { float2x3 m = M23; m[0] = float3(7, 8, 9); m[1].z = 0; return float4(m[0].xz, m[1].yz); }
technique WriteRow < float4 Expected = {7, 9, 5, 0}; > { pass { PS3(WriteRow); } }

float4 WriteMatrixSwizzle() : COLOR { float3x3 m = M33; m._m00_m11_m22 = float3(-1, -2, -3); return float4(m[0].x, m[1].y, m[2].z, m[0].z); }
technique WriteMatrixSwizzle < float4 Expected = {-1, -2, -3, 1}; > { pass { PS3(WriteMatrixSwizzle); } }

float4 WriteOneBasedSwizzle() : COLOR { float2x3 m = M23; m._23_11 = float2(-6, -1) * One; return float4(m[0].xz, m[1].yz); }
technique WriteOneBasedSwizzle < float4 Expected = {-1, 3, 5, -6}; > { pass { PS3(WriteOneBasedSwizzle); } }

float4 CompoundMatrixSwizzle() : COLOR { float2x2 m = A22; m._m00_m01 += float2(10, 20); m._m11_m10 *= 2 * One; return float4(m[0], m[1]); }
technique CompoundMatrixSwizzle < float4 Expected = {11, 22, 6, 8}; > { pass { PS3(CompoundMatrixSwizzle); } }

float4 MatrixSwizzleAssignmentValue() : COLOR { float2x2 m = A22; float2 r = (m._m01_m10 = float2(7, 8) * One); return float4(r.y, m[0].y, m[1].x, m[1].y); }
technique MatrixSwizzleAssignmentValue < float4 Expected = {8, 7, 8, 4}; > { pass { PS3(MatrixSwizzleAssignmentValue); } }

float4 MatrixSwizzleWriteInArray() : COLOR { float2x2 a[2] = {A22, A22}; int k = (int)One; a[k]._m10_m01 = float2(-3, -2); return float4(a[0][1], a[1][0].y, a[1][1].x); }
technique MatrixSwizzleWriteInArray < float4 Expected = {3, 4, -2, -3}; > { pass { PS3(MatrixSwizzleWriteInArray); } }

void FillPair(out float2 r) { r = float2(7, 8); }
float ScalePair(inout float2 r) { r *= 10; return r.x + r.y; }
float4 MatrixSwizzleOutArgument() : COLOR { float2x2 m = A22 * One; FillPair(m._m01_m10); float s = ScalePair(m._11_22); return float4(m[0], m[1].y, s); }
technique MatrixSwizzleOutArgument < float4 Expected = {10, 7, 40, 50}; > { pass { PS3(MatrixSwizzleOutArgument); } }

float4 MatrixSwizzleIntrinsicOut() : COLOR { float3x3 m = M33; sincos(float2(0, 0) * One, m._m00_m11, m._m01_m10); return float4(m[0].xy, m[1].xy); }
technique MatrixSwizzleIntrinsicOut < float4 Expected = {0, 1, 1, 0}; > { pass { PS3(MatrixSwizzleIntrinsicOut); } }

float4 MulRowVectorMatrix() : COLOR { return float4(mul(float2(1, 1) * One, M23), 0); }
technique MulRowVectorMatrix < float4 Expected = {5, 7, 9, 0}; > { pass { PS3(MulRowVectorMatrix); } }

float4 MulMatrixColumnVector() : COLOR { return float4(mul(M23, float3(1, 0, -1) * One), 0, 0); }
technique MulMatrixColumnVector < float4 Expected = {-2, -2, 0, 0}; > { pass { PS3(MulMatrixColumnVector); } }

float4 MulMatrixMatrix() : COLOR { float2x2 c = mul(M23, B32); return float4(c[0], c[1]); }
technique MulMatrixMatrix < float4 Expected = {10, 6, 22, 12}; > { pass { PS3(MulMatrixMatrix); } }

float4 MulMatrixMatrixOuter() : COLOR { float3x3 c = mul(B32, M23); return float4(c[0].x, c[1].y, c[2].z, c[2].x); }
technique MulMatrixMatrixOuter < float4 Expected = {-3, 10, 15, 7}; > { pass { PS3(MulMatrixMatrixOuter); } }

float4 MulSquare() : COLOR { float2x2 c = mul(A22, A22); return float4(c[0], c[1]); }
technique MulSquare < float4 Expected = {7, 10, 15, 22}; > { pass { PS3(MulSquare); } }

float4 MulVector4Matrix4() : COLOR { return mul(float4(1, 2, 3, 4) * One, M44); }
technique MulVector4Matrix4 < float4 Expected = {13, 14, 5, 22}; > { pass { PS3(MulVector4Matrix4); } }

float4 MulMatrix4Vector4() : COLOR { return mul(M44, float4(1, 2, 3, 4) * One); }
technique MulMatrix4Vector4 < float4 Expected = {7, 10, 7, 24}; > { pass { PS3(MulMatrix4Vector4); } }

float4 MulVector3Matrix3x4() : COLOR { return mul(float3(1, 2, -1) * One, M34); }
technique MulVector3Matrix3x4 < float4 Expected = {0, 2, 4, 6}; > { pass { PS3(MulVector3Matrix3x4); } }

float4 MulMatrix3x4Vector4() : COLOR { return float4(mul(M34, float4(1, 0, 0, 1) * One), 0); }
technique MulMatrix3x4Vector4 < float4 Expected = {3, 11, 19, 0}; > { pass { PS3(MulMatrix3x4Vector4); } }

float4 MulVector3Matrix3() : COLOR { return float4(mul(float3(1, 2, 3) * One, M33), mul(M33, float3(1, 2, 3)).z); }
technique MulVector3Matrix3 < float4 Expected = {7, 9, 11, 9}; > { pass { PS3(MulVector3Matrix3); } }

float4 MulScalar() : COLOR { float2x2 a = mul(2 * One, A22); float2x2 b = mul(A22, -One); return float4(a[0], b[1]); }
technique MulScalar < float4 Expected = {2, 4, -3, -4}; > { pass { PS3(MulScalar); } }

float4 MulVectorVector() : COLOR { return float4(mul(float3(1, 2, 3) * One, float3(4, -5, 6)), mul(One, 3.0), 0, 0); }
technique MulVectorVector < float4 Expected = {12, 3, 0, 0}; > { pass { PS3(MulVectorVector); } }

float4 MulVectorScalar() : COLOR { return mul(float4(1, 2, 3, 4), 2 * One); }
technique MulVectorScalar < float4 Expected = {2, 4, 6, 8}; > { pass { PS3(MulVectorScalar); } }

float4 ComponentwiseMultiply() : COLOR { float2x2 c = A22 * A22; return float4(c[0], c[1]); }
technique ComponentwiseMultiply < float4 Expected = {1, 4, 9, 16}; > { pass { PS3(ComponentwiseMultiply); } }

float4 MatrixArithmetic() : COLOR { float2x2 c = A22 + 1; c -= A22 / 2; c *= 2; return float4(c[0], c[1]); }
technique MatrixArithmetic < float4 Expected = {3, 4, 5, 6}; > { pass { PS3(MatrixArithmetic); } }

float4 MatrixNegationAndCompare() : COLOR { float2x2 n = -A22; bool2x2 b = A22 > 2; return float4(n[1], b[1]); }
technique MatrixNegationAndCompare < float4 Expected = {-3, -4, 1, 1}; > { pass { PS3(MatrixNegationAndCompare); } }

float4 Transpose() : COLOR { float3x2 t = transpose(M23); return float4(t[0], t[2]); }
technique Transpose < float4 Expected = {1, 4, 3, 6}; > { pass { PS3(Transpose); } }

float4 TransposeMul() : COLOR { return mul(transpose(M44), float4(1, 2, 3, 4) * One); }
technique TransposeMul < float4 Expected = {13, 14, 5, 22}; > { pass { PS3(TransposeMul); } }

float4 DeterminantSizes() : COLOR { return float4(determinant(A22), determinant(M33), determinant(M44), determinant((float3x3)M44)); }
technique DeterminantSizes < float4 Expected = {-2, 6, -91, -21}; float RelTolerance = 1e-5; > { pass { PS3(DeterminantSizes); } }

float4 TruncateMatrix() : COLOR { float3x3 m = (float3x3)M44; float2x2 s = (float2x2)M34; return float4(m[2], s[1].y); }
technique TruncateMatrix < float4 Expected = {4, 0, 1, 5}; > { pass { PS3(TruncateMatrix); } }

float2x2 Pair[2] = {1, 2, 3, 4, 5, 6, 7, 8};
float4 MatrixArrayParameter() : COLOR { return float4(Pair[0][1], Pair[1][0]); }
technique MatrixArrayParameter < float4 Expected = {3, 4, 5, 6}; > { pass { PS3(MatrixArrayParameter); } }

float4 IntMatrix() : SV_Target { int2x2 m = int2x2(7, -3, 2, 5); int2x2 q = m / 2; return float4(q[0], m[1] % 2); }
technique IntMatrix < float4 Expected = {3, -1, 0, 1}; > { pass { PS4(IntMatrix); } }

float4 MatrixFromMatrixConstructor() : COLOR { float2x2 m = float2x2(A22); float4 v = (float4)0; v.xy = m[1]; v.zw = mul(m, float2(1, 0)); return v; }
technique MatrixFromMatrixConstructor < float4 Expected = {3, 4, 1, 3}; > { pass { PS3(MatrixFromMatrixConstructor); } }

float4 MatrixCompareRows() : COLOR { float2x2 n = -A22; bool2 b = A22[1] > 2; return float4(n[1], b); }
technique MatrixCompareRows < float4 Expected = {-3, -4, 1, 1}; > { pass { PS3(MatrixCompareRows); } }
