// #pragma pack_matrix(column_major) (the default) stated explicitly, then switched to row_major
// part-way through the file: every matrix still means what its initializer says.
#pragma pack_matrix(column_major)
#include "../conformance.fxh"

float2x3 Before = {1, 2, 3, 4, 5, 6};
#pragma pack_matrix(row_major)
float2x3 After = {1, 2, 3, 4, 5, 6};
#pragma pack_matrix(column_major)
float3x2 Last = {1, -1, 0, 2, 3, 1};

float4 BeforeSwitch() : COLOR { return float4(mul(float2(1, 1), Before), Before[0].z); }
technique BeforeSwitch < float4 Expected = {5, 7, 9, 3}; > { pass { PS3(BeforeSwitch); } }

float4 AfterSwitch() : COLOR { return float4(mul(float2(1, 1), After), After[1].x); }
technique AfterSwitch < float4 Expected = {5, 7, 9, 4}; > { pass { PS3(AfterSwitch); } }

float4 BothLayoutsTogether() : COLOR { float2x2 p = mul(After, Last); float2x2 q = mul(Before, Last); return float4(p[0] - q[0], p[1]); }
technique BothLayoutsTogether < float4 Expected = {0, 0, 22, 12}; > { pass { PS3(BothLayoutsTogether); } }
