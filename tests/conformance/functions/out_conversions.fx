// Out and inout arguments whose type is not the parameter's: HLSL converts the argument into the
// parameter's type for the call and the parameter back into the argument's type when the call
// returns (Microsoft, "Functions (DirectX HLSL)": out parameters are copied back when the function
// returns, inout both ways; the copies follow the usual conversions, float to int truncating).
// fxc calls such a function through a GLSL wrapper that does the two conversions.
#include "../conformance.fxh"

float One = 1;

void SetTwoPointSevenFive(out float x) { x = 2.75 * One; }
float4 OutFloatIntoInt() : COLOR { int i; SetTwoPointSevenFive(i); return float4(i, 0, 0, 1); }
technique OutFloatIntoInt < float4 Expected = {2, 0, 0, 1}; > { pass { PS3(OutFloatIntoInt); } }

void Scale(inout float2 v) { v = v * 2.5; }
float4 InoutFloat2IntoInt2() : COLOR { int2 k = int2(1, 3) * One; Scale(k); return float4(k, 0, 1); }
technique InoutFloat2IntoInt2 < float4 Expected = {2, 7, 0, 1}; > { pass { PS3(InoutFloat2IntoInt2); } }

// The conversions happen at every call, here in a loop's condition: n = 0, 1, ..., 6.
bool Step(inout float x) { x = x + 1.5; return x < 6; }
float4 InoutInALoopCondition() : COLOR { int n = 0; int loops = 0; while (Step(n)) { loops++; } return float4(n, loops, 0, 1); }
technique InoutInALoopCondition < float4 Expected = {6, 5, 0, 1}; > { pass { PS3(InoutInALoopCondition); } }

// Intrinsics with out parameters: modf(x, out ip), sincos(x, out s, out c).
float4 IntrinsicOutsIntoInts() : COLOR { int ip; float f = modf(2.75 * One, ip); int s, c; sincos(0 * One, s, c); return float4(f, ip, s, c); }
technique IntrinsicOutsIntoInts < float4 Expected = {0.75, 2, 0, 1}; > { pass { PS3(IntrinsicOutsIntoInts); } }
