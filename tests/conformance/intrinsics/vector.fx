// Vector geometry: dot, cross, length, distance, normalize, reflect, refract, faceforward, lit.
// Microsoft: reflect(i, n) = i - 2 * n * dot(i, n); refract(i, n, eta) — "If the angle between
// i and n is too great for a given eta, refract returns (0,0,0)"; otherwise
// eta * i - (eta * dot(n, i) + sqrt(k)) * n with k = 1 - eta^2 (1 - dot(n, i)^2);
// faceforward(n, i, ng) = -n * sign(dot(i, ng)); lit(n.l, n.h, m) = (1, n.l < 0 ? 0 : n.l,
// n.l < 0 || n.h < 0 ? 0 : (n.h)^m, 1).
#include "../conformance.fxh"

float3 P = {1, 2, 3};
float3 Q = {4, -5, 6};
float3 Down = {0.6, -0.8, 0};
float3 Grazing = {0.8, -0.6, 0};
float3 Up = {0, 1, 0};
float One = 1;

float4 Dot() : COLOR { return float4(dot(P, Q), dot(P.xy, Q.xy), dot(float4(P, 1), float4(Q, 2)), dot(P.x * 2, Q.x)); }
technique Dot < float4 Expected = {12, -6, 14, 8}; > { pass { PS3(Dot); } }

float4 DotInt() : SV_Target { int2 a = int2(3, -4) * (int)One; int3 b = int3(P); return float4(dot(a, int2(2, 5)), dot(b, b), 0, 0); }
technique DotInt < float4 Expected = {-14, 14, 0, 0}; > { pass { PS4(DotInt); } }

float4 Cross() : COLOR { return float4(cross(P, float3(4, 5, 6)), 0); }
technique Cross < float4 Expected = {-3, 6, -3, 0}; > { pass { PS3(Cross); } }

float4 CrossAxes() : COLOR { float3 x = float3(One, 0, 0); float3 y = float3(0, One, 0); return float4(cross(x, y) + 2 * cross(y, x).zxy, 0); }
technique CrossAxes < float4 Expected = {-2, 0, 1, 0}; > { pass { PS3(CrossAxes); } }

float4 Length() : COLOR { return float4(length(float3(3, 4, 12) * One), length(float2(-3, 4) * One), length(-2 * One), length(float4(1, 1, 1, 1) * One)); }
technique Length < float4 Expected = {13, 5, 2, 2}; float RelTolerance = 1e-6; > { pass { PS3(Length); } }

float4 Distance() : COLOR { return float4(distance(P, float3(4, 6, 3)), distance(P.xy, P.xy), distance(-One, 2 * One), 0); }
technique Distance < float4 Expected = {5, 0, 3, 0}; float RelTolerance = 1e-6; > { pass { PS3(Distance); } }

float4 Normalize() : COLOR { return float4(normalize(float3(3, 0, 4) * One), normalize(-5 * One)); }
technique Normalize < float4 Expected = {0.6, 0, 0.8, -1}; float RelTolerance = 1e-6; > { pass { PS3(Normalize); } }

float4 NormalizeVector2() : COLOR { return float4(normalize(float2(0, -2) * One), normalize(float2(1, 1) * One)); }
technique NormalizeVector2 < float4 Expected = {0, -1, 0.707106769, 0.707106769}; float RelTolerance = 1e-6; > { pass { PS3(NormalizeVector2); } }

float4 Reflect() : COLOR { return float4(reflect(Down, Up), 0); }
technique Reflect < float4 Expected = {0.6, 0.8, 0, 0}; > { pass { PS3(Reflect); } }

float4 ReflectUnnormalised() : COLOR { return float4(reflect(float3(1, -1, 0), float3(0, 2, 0) * One), 0); }
technique ReflectUnnormalised < float4 Expected = {1, 7, 0, 0}; > { pass { PS3(ReflectUnnormalised); } }

float4 Refract() : COLOR { return float4(refract(Down, Up, 0.5 * One), 0); }
technique Refract < float4 Expected = {0.3, -0.953939201, 0, 0}; float Tolerance = 1e-6; > { pass { PS3(Refract); } }

float4 RefractPastCriticalAngle() : COLOR { return float4(refract(Grazing, Up, 1.5 * One), 1); }
technique RefractPastCriticalAngle < float4 Expected = {0, 0, 0, 1}; > { pass { PS3(RefractPastCriticalAngle); } }

float4 RefractIndexOne() : COLOR { return float4(refract(Grazing, Up, One), 0); }
technique RefractIndexOne < float4 Expected = {0.8, -0.6, 0, 0}; float Tolerance = 1e-6; > { pass { PS3(RefractIndexOne); } }

float4 RefractNormalIncidence() : COLOR { return float4(refract(-Up, Up, 0.75 * One), 0); }
technique RefractNormalIncidence < float4 Expected = {0, -1, 0, 0}; float Tolerance = 1e-6; > { pass { PS3(RefractNormalIncidence); } }

float4 FaceforwardKeeps() : COLOR { return float4(faceforward(float3(0, 0, 1), float3(0, 0, -One), float3(0, 0, 1)), 0); }
technique FaceforwardKeeps < float4 Expected = {0, 0, 1, 0}; > { pass { PS3(FaceforwardKeeps); } }

float4 FaceforwardFlips() : COLOR { return float4(faceforward(float3(0, 0.6, 0.8), float3(0, 0, One), float3(0, 0, 1)), 0); }
technique FaceforwardFlips < float4 Expected = {0, -0.6, -0.8, 0}; > { pass { PS3(FaceforwardFlips); } }

float4 Lit() : COLOR { return lit(0.5 * One, 0.8, 2); }
technique Lit < float4 Expected = {1, 0.5, 0.64, 1}; float Tolerance = 1e-6; > { pass { PS3(Lit); } }

float4 LitBackFacing() : COLOR { return lit(-0.5 * One, 0.8, 2); }
technique LitBackFacing < float4 Expected = {1, 0, 0, 1}; > { pass { PS3(LitBackFacing); } }

float4 LitNegativeHalfAngle() : COLOR { return lit(0.5 * One, -0.2, 2); }
technique LitNegativeHalfAngle < float4 Expected = {1, 0.5, 0, 1}; > { pass { PS3(LitNegativeHalfAngle); } }

float4 LitZeroDiffuse() : COLOR { return lit(0 * One, 0.5, One); }
technique LitZeroDiffuse < float4 Expected = {1, 0, 0.5, 1}; float Tolerance = 1e-6; > { pass { PS3(LitZeroDiffuse); } }

float4 LitZeroExponent() : COLOR { return lit(0.25 * One, 0.8, 0); }
technique LitZeroExponent < float4 Expected = {1, 0.25, 1, 1}; float Tolerance = 1e-6; > { pass { PS3(LitZeroExponent); } }

float4 Dst() : COLOR { return dst(float4(9, 4 * One, 4, 9), float4(7, 0.5, 7, 0.5 * One)); }
technique Dst < float4 Expected = {1, 2, 4, 0.5}; > { pass { PS3(Dst); } }

float4 DstOfDistance() : COLOR { float d = 3 * One; return dst(float4(0, d * d, d * d, 0), float4(0, 1 / d, 0, 1 / d)); }
technique DstOfDistance < float4 Expected = {1, 3, 9, 0.33333334}; float Tolerance = 1e-6; > { pass { PS3(DstOfDistance); } }

float4 DstFolded() : COLOR { return dst(float4(1, 2, 3, 4), float4(5, 6, 7, 8)); }
technique DstFolded < float4 Expected = {1, 12, 3, 8}; > { pass { PS3(DstFolded); } }
