// #pragma pack_matrix(row_major): the default layout of the matrices after it (Microsoft,
// "#pragma pack_matrix"); as with the qualifiers, layout changes memory, not meaning.
#pragma pack_matrix(row_major)
#include "../conformance.fxh"

float2x3 M23 = {1, 2, 3, 4, 5, 6};
float4x4 M44 = {1, 0, 2, 0, 0, 3, 0, 1, 4, 0, 1, 0, 0, 2, 0, 5};
column_major float2x3 C23 = {1, 2, 3, 4, 5, 6};

float4 PackedRowsRead() : COLOR { return float4(M23[1], M23._m02); }
technique PackedRowsRead < float4 Expected = {4, 5, 6, 3}; > { pass { PS3(PackedRowsRead); } }

float4 PackedMul() : COLOR { return mul(float4(1, 2, 3, 4), M44); }
technique PackedMul < float4 Expected = {13, 14, 5, 22}; > { pass { PS3(PackedMul); } }

float4 PackedMulColumn() : COLOR { return mul(M44, float4(1, 2, 3, 4)); }
technique PackedMulColumn < float4 Expected = {7, 10, 7, 24}; > { pass { PS3(PackedMulColumn); } }

float4 QualifierOverridesPragma() : COLOR { return float4(mul(float2(1, 1), C23), C23[1].z); }
technique QualifierOverridesPragma < float4 Expected = {5, 7, 9, 6}; > { pass { PS3(QualifierOverridesPragma); } }
