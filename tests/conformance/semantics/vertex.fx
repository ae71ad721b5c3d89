// Cases computed in the vertex shader: the values travel to a pass-through pixel shader in
// TEXCOORD1 (every vertex writes the same value, so the pixel reads it back unchanged).
// The expectations follow the Microsoft pages cited in the intrinsics and matrices areas.
#include "../conformance.fxh"

float4x4 M44 = {1, 0, 2, 0, 0, 3, 0, 1, 4, 0, 1, 0, 0, 2, 0, 5};
float4 V = {1, 2, 3, 4};
int4 I = {-7, 7, -7, 7};
texture Grid;
sampler2D GridPoint = sampler_state { Texture = <Grid>; MinFilter = Point; MagFilter = Point; MipFilter = Point; };

struct VOut { float4 pos : POSITION; float4 value : TEXCOORD1; };
float4 ShowPS(float4 value : TEXCOORD1) : COLOR { return value; }

VOut MulVS(float4 p : POSITION) { VOut o; o.pos = p; o.value = mul(V, M44); return o; }
technique VertexMul < float4 Expected = {13, 14, 5, 22}; float RelTolerance = 1e-6; >
{ pass { VertexShader = compile vs_3_0 MulVS(); PixelShader = compile ps_3_0 ShowPS(); } }

VOut MathVS(float4 p : POSITION) { VOut o; o.pos = p; o.value = float4(fmod(-7.5, V.y), frac(-0.25 * V.x), round(2.5 * V.x), lerp(V.x, V.w, 0.5)); return o; }
technique VertexMath < float4 Expected = {-1.5, 0.75, 2, 2.5}; float Tolerance = 1e-6; >
{ pass { VertexShader = compile vs_3_0 MathVS(); PixelShader = compile ps_3_0 ShowPS(); } }

VOut LoopVS(float4 p : POSITION) { VOut o; o.pos = p; float s = 0; for (int i = 0; i < 4; i++) s += V[i] * V[i]; o.value = float4(s, sqrt(s), 0, 1); return o; }
technique VertexLoop < float4 Expected = {30, 5.47722578, 0, 1}; float RelTolerance = 1e-6; >
{ pass { VertexShader = compile vs_3_0 LoopVS(); PixelShader = compile ps_3_0 ShowPS(); } }

VOut TextureLodVS(float4 p : POSITION) { VOut o; o.pos = p; o.value = tex2Dlod(GridPoint, float4(0.3, 0.6, 0, 0)) + tex2Dlod(GridPoint, float4(0.75, 0.25, 0, 1)); return o; }
technique VertexTextureFetch < float4 Expected = {2, 2, 1, 2}; >
{ pass { VertexShader = compile vs_3_0 TextureLodVS(); PixelShader = compile ps_3_0 ShowPS(); } }

struct VOut4 { float4 pos : SV_Position; float4 value : TEXCOORD1; };
float4 ShowPS4(float4 pos : SV_Position, float4 value : TEXCOORD1) : SV_Target { return value; }
VOut4 IntegerVS(float4 p : POSITION) { VOut4 o; o.pos = p; o.value = float4(I / 2) + float4(I % 2) * 10; return o; }
technique VertexIntegerDivision < float4 Expected = {-13, 13, -13, 13}; >
{ pass { SetVertexShader(CompileShader(vs_4_0, IntegerVS())); SetPixelShader(CompileShader(ps_4_0, ShowPS4())); } }

VOut4 VertexIdVS(float4 p : POSITION, uint id : SV_VertexID) { VOut4 o; o.pos = p; o.value = float4(id < 4, 0, 0, 1); return o; }
technique VertexIdBelowFour < float4 Expected = {1, 0, 0, 1}; >
{ pass { SetVertexShader(CompileShader(vs_4_0, VertexIdVS())); SetPixelShader(CompileShader(ps_4_0, ShowPS4())); } }

VOut SwizzleVS(float4 p : POSITION) { VOut o; o.pos = p; float4 a = V.wzyx; a.xz = V.yy; o.value = a; return o; }
technique VertexSwizzleWrites < float4 Expected = {2, 3, 2, 1}; >
{ pass { VertexShader = compile vs_3_0 SwizzleVS(); PixelShader = compile ps_3_0 ShowPS(); } }

VOut NormalStreamVS(float4 p : POSITION, float3 n : NORMAL, float3 t : TANGENT, float3 b : BINORMAL) { VOut o; o.pos = p; o.value = float4(cross(t, b) - n, dot(n, n)); return o; }
technique VertexTangentFrameStreams < float4 Expected = {0, 0, 0, 1}; >
{ pass { VertexShader = compile vs_3_0 NormalStreamVS(); PixelShader = compile ps_3_0 ShowPS(); } }
