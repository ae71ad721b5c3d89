// Swizzles: reads (repeats, reordering, rgba names, on scalars), writes through swizzles
// (masked and reordered), and swizzles of swizzles.  Microsoft, "Per-Component Math Operations":
// components are named xyzw or rgba (not mixed); a write mask may not repeat a component.
#include "../conformance.fxh"

float4 V = {1, 2, 3, 4};
float S = 5;
int4 I = {10, 20, 30, 40};

float4 Identity() : COLOR { return V.xyzw; }
technique Identity < float4 Expected = {1, 2, 3, 4}; > { pass { PS3(Identity); } }

float4 Reverse() : COLOR { return V.wzyx; }
technique Reverse < float4 Expected = {4, 3, 2, 1}; > { pass { PS3(Reverse); } }

float4 Repeat() : COLOR { return V.xxyy + V.wwww * 10; }
technique Repeat < float4 Expected = {41, 41, 42, 42}; > { pass { PS3(Repeat); } }

float4 ColorNames() : COLOR { return V.bgra; }
technique ColorNames < float4 Expected = {3, 2, 1, 4}; > { pass { PS3(ColorNames); } }

float4 ShortSwizzles() : COLOR { return float4(V.zx, V.y, V.w); }
technique ShortSwizzles < float4 Expected = {3, 1, 2, 4}; > { pass { PS3(ShortSwizzles); } }

float4 ScalarSwizzle() : COLOR { return S.xxxx * float4(1, 2, 3, 4) + S.x; }
technique ScalarSwizzle < float4 Expected = {10, 15, 20, 25}; > { pass { PS3(ScalarSwizzle); } }

float4 ScalarSwizzleRgba() : COLOR { float2 t = S.rr; return float4(t, S.r, 1); }
technique ScalarSwizzleRgba < float4 Expected = {5, 5, 5, 1}; > { pass { PS3(ScalarSwizzleRgba); } }

float4 SwizzleOfSwizzle() : COLOR { return V.wzyx.yxwz.xxyy; }
technique SwizzleOfSwizzle < float4 Expected = {3, 3, 4, 4}; > { pass { PS3(SwizzleOfSwizzle); } }

float4 SwizzleOfExpression() : COLOR { return (V + 1).zyx.xxyz.wzyx + float4(0, 0, 0, 0); }
technique SwizzleOfExpression < float4 Expected = {2, 3, 4, 4}; > { pass { PS3(SwizzleOfExpression); } }

float4 WriteMask() : COLOR { float4 a = 0; a.xz = V.yw; return a; }
technique WriteMask < float4 Expected = {2, 0, 4, 0}; > { pass { PS3(WriteMask); } }

float4 WriteReordered() : COLOR { float4 a = V; a.wx = float2(7, 8); return a; }
technique WriteReordered < float4 Expected = {8, 2, 3, 7}; > { pass { PS3(WriteReordered); } }

float4 WriteReversedAll() : COLOR { float4 a; a.wzyx = V; return a; }
technique WriteReversedAll < float4 Expected = {4, 3, 2, 1}; > { pass { PS3(WriteReversedAll); } }

float4 WriteScalarBroadcast() : COLOR { float4 a = V; a.yzw = S; return a; }
technique WriteScalarBroadcast < float4 Expected = {1, 5, 5, 5}; > { pass { PS3(WriteScalarBroadcast); } }

float4 WriteColorNames() : COLOR { float4 c = 0; c.rg = V.ba; c.a = 9; return c; }
technique WriteColorNames < float4 Expected = {3, 4, 0, 9}; > { pass { PS3(WriteColorNames); } }

float4 SwapThroughSwizzle() : COLOR { float4 a = V; a.xy = a.yx; a.zw = a.wz; return a; }
technique SwapThroughSwizzle < float4 Expected = {2, 1, 4, 3}; > { pass { PS3(SwapThroughSwizzle); } }

float4 SelfReferencingWrite() : COLOR { float4 a = V; a.yzw = a.xyz; return a; }
technique SelfReferencingWrite < float4 Expected = {1, 1, 2, 3}; > { pass { PS3(SelfReferencingWrite); } }

float4 IntSwizzles() : SV_Target { int4 a = I.wzyx; a.xy += I.zz; return a; }
technique IntSwizzles < float4 Expected = {70, 60, 20, 10}; > { pass { PS4(IntSwizzles); } }

float4 SwizzleOutParameter() : COLOR { float4 a = V; sincos(0, a.w, a.x); return a; }
technique SwizzleOutParameter < float4 Expected = {1, 2, 3, 0}; > { pass { PS3(SwizzleOutParameter); } }

void Twice(inout float2 v) { v *= 2; }
float4 SwizzleInoutParameter() : COLOR { float4 a = V; Twice(a.wy); return a; }
technique SwizzleInoutParameter < float4 Expected = {1, 4, 3, 8}; > { pass { PS3(SwizzleInoutParameter); } }

float4 ComponentIndex() : COLOR { float4 a = V; a[2] = 9; return float4(a[0], a[1], a[2], V[3]); }
technique ComponentIndex < float4 Expected = {1, 2, 9, 4}; > { pass { PS3(ComponentIndex); } }

float4 SwizzleInCondition() : COLOR { float4 a = V; return a.x < a.y ? a.yxwz : a; }
technique SwizzleInCondition < float4 Expected = {2, 1, 4, 3}; > { pass { PS3(SwizzleInCondition); } }

float4 SwizzleOfConstructor() : COLOR { return float4(float3(V.x, 6, 7).zyx, float2(8, 9).y); }
technique SwizzleOfConstructor < float4 Expected = {7, 6, 1, 9}; > { pass { PS3(SwizzleOfConstructor); } }

float4 SwizzleArrayElement() : COLOR { float4 arr[2] = { V, V * 2 }; arr[1].zw = arr[0].xy; return arr[1]; }
technique SwizzleArrayElement < float4 Expected = {2, 4, 1, 2}; > { pass { PS3(SwizzleArrayElement); } }

struct Pair { float4 a; float2 b; };
float4 SwizzleStructMember() : COLOR { Pair p; p.a = V; p.b = V.wx; p.a.yw = p.b; return p.a; }
technique SwizzleStructMember < float4 Expected = {1, 4, 3, 1}; > { pass { PS3(SwizzleStructMember); } }
