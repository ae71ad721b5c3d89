// Multiple render targets and depth output.  Microsoft, "Semantics": COLORn / SV_Targetn write
// render target n; DEPTH / SV_Depth replace the pixel's depth (clamped to the viewport's [0, 1]
// depth range).  Every COLOR output is read back, and the depth buffer for DEPTH cases.
#include "../conformance.fxh"

float One = 1;

struct Two { float4 a : COLOR0; float4 b : COLOR1; };
Two TwoTargetsPS() { Two o; o.a = float4(1, 2, 3, 4); o.b = float4(5, 6, 7, 8); return o; }
technique TwoTargets < float4 Expected0 = {1, 2, 3, 4}; float4 Expected1 = {5, 6, 7, 8}; > { pass { PS3(TwoTargetsPS); } }

struct Four { float4 c2 : COLOR2; float4 c0 : COLOR0; float4 c3 : COLOR3; float4 c1 : COLOR1; };
Four FourTargetsPS() { Four o; o.c0 = 10; o.c1 = 11; o.c2 = 12; o.c3 = 13; return o; }
technique FourTargetsOutOfOrder < float4 Expected0 = {10, 10, 10, 10}; float4 Expected1 = {11, 11, 11, 11}; float4 Expected2 = {12, 12, 12, 12}; float4 Expected3 = {13, 13, 13, 13}; >
{ pass { PS3(FourTargetsPS); } }

void OutTargetsPS(out float4 c1 : COLOR1, out float4 c0 : COLOR0) { c0 = float4(0.5, 0, 0, 1); c1 = float4(0, 0.25, 0, 1); }
technique TargetsAsOutParameters < float4 Expected0 = {0.5, 0, 0, 1}; float4 Expected1 = {0, 0.25, 0, 1}; > { pass { PS3(OutTargetsPS); } }

struct Sv { float4 t1 : SV_Target1; float4 t0 : SV_Target0; };
Sv SvTargetsPS() { Sv o; o.t0 = float4(-1, -2, -3, -4); o.t1 = float4(1e6, 2e-6, 0, 1); return o; }
technique SvTargets < float4 Expected0 = {-1, -2, -3, -4}; float4 Expected1 = {1e6, 2e-6, 0, 1}; > { pass { PS4(SvTargetsPS); } }

float4 SvTargetNoIndexPS() : SV_Target { return float4(3, 2, 1, 0); }
technique SvTargetWithoutIndex < float4 Expected0 = {3, 2, 1, 0}; > { pass { PS4(SvTargetNoIndexPS); } }

float4 ColorNoIndexPS() : COLOR { return float4(0, 1, 2, 3); }
technique ColorWithoutIndex < float4 Expected0 = {0, 1, 2, 3}; > { pass { PS3(ColorNoIndexPS); } }

float4 FloatTargetRangePS() : COLOR { return float4(-5, 1e10, 1e-10, 65536); }
technique FloatTargetKeepsRange < float4 Expected = {-5, 1e10, 1e-10, 65536}; float RelTolerance = 1e-6; > { pass { PS3(FloatTargetRangePS); } }

struct WithDepth { float4 c : COLOR0; float d : DEPTH; };
WithDepth DepthPS() { WithDepth o; o.c = float4(1, 0, 0, 1); o.d = 0.25 * One; return o; }
technique DepthOutput < float4 Expected = {1, 0, 0, 1}; float ExpectedDepth = 0.25; > { pass { PS3(DepthPS); } }

float4 DepthOutParamPS(out float d : DEPTH) : COLOR { d = 0.125 * One; return 1; }
technique DepthAsOutParameter < float ExpectedDepth = 0.125; > { pass { PS3(DepthOutParamPS); } }

struct SvDepth { float4 c : SV_Target; float d : SV_Depth; };
SvDepth SvDepthPS(float4 pos : SV_Position) { SvDepth o; o.c = pos; o.d = pos.x / 8; return o; }
technique SvDepthPerPixel < float ExpectedDepth = 0.4375; int2 Size = {4, 4}; int2 Pixel = {3, 0}; > { pass { PS4(SvDepthPS); } }

float4 DepthClampedPS(out float d : DEPTH) : COLOR { d = 1.5 * One; return 1; }
technique DepthIsClamped < float ExpectedDepth = 1; > { pass { PS3(DepthClampedPS); } }

struct MrtDepth { float4 a : SV_Target0; float4 b : SV_Target1; float d : SV_Depth; };
MrtDepth MrtDepthPS(float2 uv : TEXCOORD0) { MrtDepth o; o.a = float4(uv, 0, 1); o.b = float4(1 - uv, 0, 1); o.d = uv.y; return o; }
technique TargetsAndDepth < float4 Expected0 = {0.75, 0.25, 0, 1}; float4 Expected1 = {0.25, 0.75, 0, 1}; float ExpectedDepth = 0.25; int2 Size = {2, 2}; int2 Pixel = {1, 0}; >
{ pass { PS4(MrtDepthPS); } }
