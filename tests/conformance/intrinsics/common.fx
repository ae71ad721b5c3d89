// abs, sign, min, max, clamp, saturate, lerp, step, smoothstep, mad.
// Microsoft: sign — "-1 if x is less than zero; 0 if x equals zero; and 1 if x is greater than
// zero" (an int result); lerp(x, y, s) = x + s(y - x), s is not clamped; step(y, x) = (x >= y) ?
// 1 : 0; smoothstep(min, max, x) — 0 if x < min, 1 if x > max, else a smooth Hermite
// interpolation; saturate clamps to [0, 1]; mad(m, a, b) = m * a + b.
#include "../conformance.fxh"

float4 F = {-2.5, 0, 3.25, -0.0};
int4 I = {-7, 0, 5, -2147483647};
uint4 U = {3, 4000000000, 7, 0};
float4 A = {1, -2, 3, 0.5};
float4 B = {2, -3, 1, 0.5};

float4 AbsFloat() : COLOR { return abs(F); }
technique AbsFloat < float4 Expected = {2.5, 0, 3.25, 0}; > { pass { PS3(AbsFloat); } }

float4 AbsInt() : SV_Target { int4 a = abs(I); return float4(a.xyz, a.w == 2147483647); }
technique AbsInt < float4 Expected = {7, 0, 5, 1}; > { pass { PS4(AbsInt); } }

float4 SignFloat() : COLOR { return sign(F); }
technique SignFloat < float4 Expected = {-1, 0, 1, 0}; > { pass { PS3(SignFloat); } }

float4 SignInt() : SV_Target { return sign(I); }
technique SignInt < float4 Expected = {-1, 0, 1, -1}; > { pass { PS4(SignInt); } }

float4 SignReturnsInt() : SV_Target { int4 s = sign(F); return s / 2 + s * 3; }
technique SignReturnsInt < float4 Expected = {-3, 0, 3, 0}; > { pass { PS4(SignReturnsInt); } }

float4 MinFloat() : COLOR { return min(A, B); }
technique MinFloat < float4 Expected = {1, -3, 1, 0.5}; > { pass { PS3(MinFloat); } }

float4 MaxFloat() : COLOR { return max(A, B); }
technique MaxFloat < float4 Expected = {2, -2, 3, 0.5}; > { pass { PS3(MaxFloat); } }

float4 MinMaxInt() : SV_Target { return float4(min(I.x, I.y), max(I.x, I.z), min(I.w, -5), max(I.w, I.x)); }
technique MinMaxInt < float4 Expected = {-7, 5, -2147483647, -7}; > { pass { PS4(MinMaxInt); } }

float4 MinMaxUint() : SV_Target { uint a = min(U.x, U.y); uint b = max(U.x, U.y); return float4(a, b >> 16, max(U.z, U.w), min(U.z, U.w)); }
technique MinMaxUint < float4 Expected = {3, 61035, 7, 0}; > { pass { PS4(MinMaxUint); } }

float4 MinMaxScalarAndVector() : COLOR { return max(A, 0.75) + min(B, 1.0); }
technique MinMaxScalarAndVector < float4 Expected = {2, -2.25, 4, 1.25}; > { pass { PS3(MinMaxScalarAndVector); } }

float4 Clamp() : COLOR { return clamp(float4(5, -1, 0.5, 3), 0, 3); }
technique Clamp < float4 Expected = {3, 0, 0.5, 3}; > { pass { PS3(Clamp); } }

float4 ClampVectorBounds() : COLOR { return clamp(A * 2, float4(0, -3, 0, 0), float4(1, 0, 5, 0.5)); }
technique ClampVectorBounds < float4 Expected = {1, -3, 5, 0.5}; > { pass { PS3(ClampVectorBounds); } }

float4 ClampInt() : SV_Target { return clamp(I, -5, 4); }
technique ClampInt < float4 Expected = {-5, 0, 4, -5}; > { pass { PS4(ClampInt); } }

float4 Saturate() : COLOR { return saturate(float4(-0.5, 1.5, 0.25, 1)); }
technique Saturate < float4 Expected = {0, 1, 0.25, 1}; > { pass { PS3(Saturate); } }

float4 SaturateOfExpression() : COLOR { return saturate(A - B); }
technique SaturateOfExpression < float4 Expected = {0, 1, 1, 0}; > { pass { PS3(SaturateOfExpression); } }

float4 Lerp() : COLOR { return lerp(float4(2, 0, -1, 10), float4(4, 10, 1, 20), float4(0.25, 0.5, 0.75, 0)); }
technique Lerp < float4 Expected = {2.5, 5, 0.5, 10}; > { pass { PS3(Lerp); } }

float4 LerpExtrapolates() : COLOR { return lerp(0, 10, float4(1.5, -0.5, 2, 1)); }
technique LerpExtrapolates < float4 Expected = {15, -5, 20, 10}; > { pass { PS3(LerpExtrapolates); } }

float4 LerpScalarWeight() : COLOR { return lerp(A, B, 0.5); }
technique LerpScalarWeight < float4 Expected = {1.5, -2.5, 2, 0.5}; > { pass { PS3(LerpScalarWeight); } }

float4 Step() : COLOR { return step(float4(0.5, 1, 0, -1), float4(0.5, 0.5, F.w, -2)); }
technique Step < float4 Expected = {1, 0, 1, 0}; > { pass { PS3(Step); } }

float4 StepArgumentOrder() : COLOR { return float4(step(A.x, B.x), step(B.x, A.x), step(0, A.y), step(A.y, 0)); }
technique StepArgumentOrder < float4 Expected = {1, 0, 0, 1}; > { pass { PS3(StepArgumentOrder); } }

float4 Smoothstep() : COLOR { return smoothstep(0, 1, float4(0.5, 0.25, -1, 2)); }
technique Smoothstep < float4 Expected = {0.5, 0.15625, 0, 1}; > { pass { PS3(Smoothstep); } }

float4 SmoothstepRange() : COLOR { return smoothstep(float4(2, 0, -1, 1), float4(4, 2, 1, 3), float4(3, 0.5, 1, 1)); }
technique SmoothstepRange < float4 Expected = {0.5, 0.15625, 1, 0}; > { pass { PS3(SmoothstepRange); } }

float4 Mad() : SV_Target { return mad(A, B, float4(4, 1, -1, 0.75)); }
technique Mad < float4 Expected = {6, 7, 2, 1}; > { pass { PS5(Mad); } }

float4 MadInt() : SV_Target { int4 r = mad(I.xyzx, int4(3, 2, -1, 0), int4(1, 2, 3, 4)); return r; }
technique MadInt < float4 Expected = {-20, 2, -2, 4}; > { pass { PS5(MadInt); } }
