// Vertex outputs reach pixel inputs by semantic, whatever the order or the grouping of the
// parameters and struct members (Microsoft, "Semantics": "the semantic ... links the output of
// one stage to the input of the next").  The quad's vertex streams are documented in
// docs/conformance.md: TEXCOORDn (n >= 1) = (u, v, n, 1), COLOR0 = (0.25, 0.5, 0.75, 1),
// COLOR1 = (0.125, 0.375, 0.625, 0.875), NORMAL0 = (0, 0, 1, 0).
#include "../conformance.fxh"

struct Out3 { float4 pos : POSITION; float4 c : COLOR0; float4 t5 : TEXCOORD5; float2 uv : TEXCOORD0; float4 t2 : TEXCOORD2; };
Out3 ThreeVaryingsVS(float4 p : POSITION, float2 uv : TEXCOORD0)
{
    Out3 o;
    o.pos = p;
    o.uv = uv;
    o.c = float4(0.125, 0.25, 0.5, 1);
    o.t5 = float4(5, 50, 500, 5000);
    o.t2 = float4(2, 20, 200, 2000);
    return o;
}

float4 ReorderedPS(float4 t2 : TEXCOORD2, float4 c : COLOR0, float4 t5 : TEXCOORD5) : COLOR { return t5 + t2 * 10 + c; }
technique ParametersInAnotherOrder < float4 Expected = {25.125, 250.25, 2500.5, 25001}; float RelTolerance = 1e-6; >
{ pass { VertexShader = compile vs_3_0 ThreeVaryingsVS(); PixelShader = compile ps_3_0 ReorderedPS(); } }

struct In3 { float4 t5 : TEXCOORD5; float4 t2 : TEXCOORD2; };
float4 StructInPS(In3 i, float4 c : COLOR0) : COLOR { return i.t5 - i.t2 + c * 8; }
technique StructOfOtherShape < float4 Expected = {4, 32, 304, 3008}; float RelTolerance = 1e-6; >
{ pass { VertexShader = compile vs_3_0 ThreeVaryingsVS(); PixelShader = compile ps_3_0 StructInPS(); } }

float4 SubsetPS(float4 t5 : TEXCOORD5) : COLOR { return t5 / 5; }
technique PixelReadsASubset < float4 Expected = {1, 10, 100, 1000}; float RelTolerance = 1e-6; >
{ pass { VertexShader = compile vs_3_0 ThreeVaryingsVS(); PixelShader = compile ps_3_0 SubsetPS(); } }

float4 NarrowerPS(float2 t2 : TEXCOORD2, float c : COLOR0) : COLOR { return float4(t2, c, 0); }
technique PixelReadsFewerComponents < float4 Expected = {2, 20, 0.125, 0}; float RelTolerance = 1e-6; >
{ pass { VertexShader = compile vs_3_0 ThreeVaryingsVS(); PixelShader = compile ps_3_0 NarrowerPS(); } }

void OutParamsVS(float4 p : POSITION, out float4 pos : POSITION, out float3 b : TEXCOORD4, out float a : TEXCOORD1)
{
    pos = p;
    a = 7;
    b = float3(1, 2, 3);
}
float4 OutParamsPS(float3 b : TEXCOORD4, float a : TEXCOORD1) : COLOR { return float4(b * a, a); }
technique VertexOutParameters < float4 Expected = {7, 14, 21, 7}; float RelTolerance = 1e-6; >
{ pass { VertexShader = compile vs_3_0 OutParamsVS(); PixelShader = compile ps_3_0 OutParamsPS(); } }

float4 StreamsPS(float4 t1 : TEXCOORD1, float4 t3 : TEXCOORD3) : COLOR { return float4(t1.zw, t3.zw); }
struct StreamsOut { float4 pos : POSITION; float4 t1 : TEXCOORD1; float4 t3 : TEXCOORD3; };
StreamsOut StreamsVS(float4 p : POSITION, float4 t3 : TEXCOORD3, float4 t1 : TEXCOORD1) { StreamsOut o; o.pos = p; o.t1 = t1; o.t3 = t3; return o; }
technique VertexStreamsBySemantic < float4 Expected = {1, 1, 3, 1}; float RelTolerance = 1e-6; >
{ pass { VertexShader = compile vs_3_0 StreamsVS(); PixelShader = compile ps_3_0 StreamsPS(); } }

struct ColorOut { float4 pos : POSITION; float4 c1 : COLOR1; float4 c0 : COLOR0; float3 n : TEXCOORD0; };
ColorOut ColorStreamsVS(float4 p : POSITION, float4 c0 : COLOR0, float3 n : NORMAL, float4 c1 : COLOR1) { ColorOut o; o.pos = p; o.c0 = c0; o.c1 = c1; o.n = n; return o; }
float4 ColorStreamsPS(float4 c0 : COLOR0, float4 c1 : COLOR1, float3 n : TEXCOORD0) : COLOR { return c0 + c1 + float4(n, 0); }
technique ColorAndNormalStreams < float4 Expected = {0.375, 0.875, 2.375, 1.875}; float Tolerance = 1e-5; >
{ pass { VertexShader = compile vs_3_0 ColorStreamsVS(); PixelShader = compile ps_3_0 ColorStreamsPS(); } }

float4 InterpolatedPS(float4 t1 : TEXCOORD1) : COLOR { return t1; }
struct InterpOut { float4 pos : POSITION; float4 t1 : TEXCOORD1; };
InterpOut InterpolatedVS(float4 p : POSITION, float2 uv : TEXCOORD0) { InterpOut o; o.pos = p; o.t1 = float4(uv * 8, 1 - uv.x, uv.y); return o; }
technique InterpolatedAtPixelCentre < float4 Expected = {5, 3, 0.375, 0.375}; int2 Size = {4, 4}; int2 Pixel = {2, 1}; float Tolerance = 1e-5; >
{ pass { VertexShader = compile vs_3_0 InterpolatedVS(); PixelShader = compile ps_3_0 InterpolatedPS(); } }

struct V4Out { float4 pos : SV_Position; nointerpolation int4 id : TEXCOORD1; float4 f : TEXCOORD0; };
V4Out IntegerVaryingVS(float4 p : POSITION, float2 uv : TEXCOORD0) { V4Out o; o.pos = p; o.id = int4(-3, 7, 11, 0); o.f = float4(uv, 0.5, 1); return o; }
float4 IntegerVaryingPS(float4 f : TEXCOORD0, nointerpolation int4 id : TEXCOORD1) : SV_Target { return float4(id.xyz, f.z); }
technique IntegerVarying < float4 Expected = {-3, 7, 11, 0.5}; >
{ pass { SetVertexShader(CompileShader(vs_4_0, IntegerVaryingVS())); SetPixelShader(CompileShader(ps_4_0, IntegerVaryingPS())); } }

float4 QuadUvPS(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0, 1); }
technique TexcoordOriginTopLeft < float4 Expected = {0.125, 0.125, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {0, 0}; > { pass { PS3(QuadUvPS); } }
technique TexcoordGrowsDownwards < float4 Expected = {0.125, 0.875, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {0, 3}; > { pass { PS3(QuadUvPS); } }
technique TexcoordGrowsRightwards < float4 Expected = {0.875, 0.375, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 1}; > { pass { PS3(QuadUvPS); } }
