// row_major / column_major declarations: they change how the effect's data is laid out in
// memory, never what the matrix means (Microsoft, "Per-Component Math Operations": "Matrix
// packing order ... does not affect the way matrix components are accessed"); rows stay rows.
#include "../conformance.fxh"

row_major float2x3 R23 = {1, 2, 3, 4, 5, 6};
column_major float2x3 C23 = {1, 2, 3, 4, 5, 6};
row_major float3x3 R33 = {2, 0, 1, 1, 3, 2, 1, 1, 2};
column_major float3x3 C33 = {2, 0, 1, 1, 3, 2, 1, 1, 2};
row_major float4x4 R44 = {1, 0, 2, 0, 0, 3, 0, 1, 4, 0, 1, 0, 0, 2, 0, 5};
column_major float4x4 C44 = {1, 0, 2, 0, 0, 3, 0, 1, 4, 0, 1, 0, 0, 2, 0, 5};
row_major float3x2 R32 = {1, -1, 0, 2, 3, 1};
column_major float3x2 C32 = {1, -1, 0, 2, 3, 1};

float4 RowMajorRows() : COLOR { return float4(R23[0].yz, R23[1].xz); }
technique RowMajorRows < float4 Expected = {2, 3, 4, 6}; > { pass { PS3(RowMajorRows); } }

float4 ColumnMajorRows() : COLOR { return float4(C23[0].yz, C23[1].xz); }
technique ColumnMajorRows < float4 Expected = {2, 3, 4, 6}; > { pass { PS3(ColumnMajorRows); } }

float4 RowMajorMul() : COLOR { return float4(mul(float2(1, 1), R23), mul(R23, float3(1, 0, -1)).x); }
technique RowMajorMul < float4 Expected = {5, 7, 9, -2}; > { pass { PS3(RowMajorMul); } }

float4 ColumnMajorMul() : COLOR { return float4(mul(float2(1, 1), C23), mul(C23, float3(1, 0, -1)).x); }
technique ColumnMajorMul < float4 Expected = {5, 7, 9, -2}; > { pass { PS3(ColumnMajorMul); } }

float4 LayoutsAgreeSquare() : COLOR { return float4(mul(float3(1, 2, 3), R33) - mul(float3(1, 2, 3), C33), determinant(R33) - determinant(C33)); }
technique LayoutsAgreeSquare < float4 Expected = {0, 0, 0, 0}; > { pass { PS3(LayoutsAgreeSquare); } }

float4 RowMajorVector4() : COLOR { return mul(float4(1, 2, 3, 4), R44); }
technique RowMajorVector4 < float4 Expected = {13, 14, 5, 22}; > { pass { PS3(RowMajorVector4); } }

float4 ColumnMajorVector4() : COLOR { return mul(C44, float4(1, 2, 3, 4)); }
technique ColumnMajorVector4 < float4 Expected = {7, 10, 7, 24}; > { pass { PS3(ColumnMajorVector4); } }

float4 MixedLayoutsProduct() : COLOR { float2x2 a = mul(R23, C32); float2x2 b = mul(C23, R32); return float4(a[0] - b[0], a[1]); }
technique MixedLayoutsProduct < float4 Expected = {0, 0, 22, 12}; > { pass { PS3(MixedLayoutsProduct); } }

float4 ColumnMajorSwizzle() : COLOR { return float4(C44._m01_m10, C44._m32, C44[3].w); }
technique ColumnMajorSwizzle < float4 Expected = {0, 0, 0, 5}; > { pass { PS3(ColumnMajorSwizzle); } }

float4 ColumnMajorElements() : COLOR { return float4(C32[0][1], C32[2][0], C32._m11, C32._32); }
technique ColumnMajorElements < float4 Expected = {-1, 3, 2, 1}; > { pass { PS3(ColumnMajorElements); } }

float4 LocalRowMajor() : COLOR { row_major float2x2 m = float2x2(1, 2, 3, 4); column_major float2x2 n = m; return float4(n[1], mul(float2(1, 0), n)); }
technique LocalRowMajor < float4 Expected = {3, 4, 1, 2}; > { pass { PS3(LocalRowMajor); } }

float4 Sm4RowMajor() : SV_Target { return float4(mul(R23, float3(0, 1, 0)), mul(float3(0, 0, 1), R32)); }
technique Sm4RowMajor < float4 Expected = {2, 5, 3, 1}; > { pass { PS4(Sm4RowMajor); } }
