// Floating-point classes and reductions: isnan, isinf, isfinite on NaN and infinities made at
// run time (0/0, 1/0 from a parameter), all, any.  Microsoft: all — "True if all components of
// the x parameter are non-zero"; any — "True if any components of the x parameter are non-zero".
#include "../conformance.fxh"

float Zero = 0;
float Huge = 3.0e38;
float4 V = {1, 2, 3, 4};
float4 W = {1, 0, 3, 4};
int4 I = {0, 0, 7, 0};

float4 IsNan() : SV_Target { float4 x = float4(Zero / Zero, 1 / Zero, -1 / Zero, 1); return isnan(x); }
technique IsNan < float4 Expected = {1, 0, 0, 0}; > { pass { PS4(IsNan); } }

float4 IsInf() : SV_Target { float4 x = float4(Zero / Zero, 1 / Zero, -1 / Zero, 1); return isinf(x); }
technique IsInf < float4 Expected = {0, 1, 1, 0}; > { pass { PS4(IsInf); } }

float4 IsFinite() : SV_Target { float4 x = float4(Zero / Zero, 1 / Zero, -1 / Zero, 1); return isfinite(x); }
technique IsFinite < float4 Expected = {0, 0, 0, 1}; > { pass { PS4(IsFinite); } }

float4 OverflowIsInf() : SV_Target { return float4(isinf(Huge), isinf(Huge * 10), isfinite(Huge), isfinite(-Huge * 10)); }
technique OverflowIsInf < float4 Expected = {0, 1, 1, 0}; > { pass { PS4(OverflowIsInf); } }

float4 NanPropagates() : SV_Target { float n = Zero / Zero; return float4(isnan(n + 1), isnan(n * 2), isnan(-n), isnan(sqrt(n))); }
technique NanPropagates < float4 Expected = {1, 1, 1, 1}; > { pass { PS4(NanPropagates); } }

float4 ClassifySm3() : COLOR { float4 x = float4(Zero / Zero, 1 / Zero, 2, 0); return float4(isnan(x.x), isinf(x.y), isfinite(x.z), isnan(x.w)); }
technique ClassifySm3 < float4 Expected = {1, 1, 1, 0}; > { pass { PS3(ClassifySm3); } }

float4 All() : COLOR { return float4(all(V), all(W), all(V.xy > 0), all(-Zero)); }
technique All < float4 Expected = {1, 0, 1, 0}; > { pass { PS3(All); } }

float4 Any() : COLOR { return float4(any(V), any(W - W), any(float4(0, 0, -0.5, 0)), any(Zero)); }
technique Any < float4 Expected = {1, 0, 1, 0}; > { pass { PS3(Any); } }

float4 AllAnyInts() : SV_Target { return float4(all(I), any(I), all(I.xyw == 0), any(I.xy)); }
technique AllAnyInts < float4 Expected = {0, 1, 1, 0}; > { pass { PS4(AllAnyInts); } }

float4 AllAnyBools() : COLOR { bool3 b = bool3(true, V.x > 0, W.y != 0); return float4(all(b), any(b), all(b.xy), any(!b)); }
technique AllAnyBools < float4 Expected = {0, 1, 1, 1}; > { pass { PS3(AllAnyBools); } }

float4 AllAnyMatrix() : COLOR { float2x2 m = float2x2(V); float2x2 z = float2x2(W); return float4(all(m), all(z), any(z), any(m - m)); }
technique AllAnyMatrix < float4 Expected = {1, 0, 1, 0}; > { pass { PS3(AllAnyMatrix); } }

float4 InfinityArithmetic() : SV_Target { float inf = 1 / Zero; return float4(isinf(inf * 0.5), isnan(inf * Zero), isinf(inf + inf), isinf(-inf * 2)); }
technique InfinityArithmetic < float4 Expected = {1, 1, 1, 1}; string Note = "inf * 0 is NaN in IEEE 754, which Direct3D 10 follows"; >
{ pass { PS4(InfinityArithmetic); } }
