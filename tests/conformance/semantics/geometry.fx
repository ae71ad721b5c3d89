// Geometry shaders between the vertex and the pixel shader (Microsoft, "Geometry-Shader Stage"):
// the GS reads every vertex of its input primitive by semantic, the pixel shader reads what the GS
// appends, RestartStrip ends a strip, SV_PrimitiveID counts the draw's primitives from 0.  The
// quad is a strip of two triangles: primitive 0 is the upper-left one (corners (0,0) (1,0) (0,1)
// in (u, v)), primitive 1 the lower-right one.  es300 has no geometry shaders: fxc refuses the file.
#include "../conformance.fxh"

#define NO_ES300 string XFail_es300 = "es300 has no geometry shaders: fxc refuses the pass"
#define GS_PASS(gs, ps) SetVertexShader(CompileShader(vs_4_0, QuadVS4())); \
    SetGeometryShader(CompileShader(gs_4_0, gs())); SetPixelShader(CompileShader(ps_4_0, ps()))

[maxvertexcount(3)]
void PassThroughGS(triangle QuadOut4 i[3], inout TriangleStream<QuadOut4> s)
{
    for (int k = 0; k < 3; k++)
        s.Append(i[k]);
}
float4 UvPS(QuadOut4 i) : SV_Target { return float4(i.uv, 0, 1); }
technique PassThroughKeepsVaryings < float4 Expected = {0.625, 0.125, 0, 1}; float ExpectedDepth = 0.5;
                                     int2 Size = {4, 4}; int2 Pixel = {2, 0}; float Tolerance = 1e-5; NO_ES300; >
{ pass { GS_PASS(PassThroughGS, UvPS); } }

// COLOR0 is (0.25, 0.5, 0.75, 1) at every vertex: the sum of the three is the same at every pixel
struct ColourOut { float4 pos : SV_Position; float4 c : COLOR0; };
ColourOut ColourVS(float4 p : POSITION, float4 c : COLOR0) { ColourOut o; o.pos = p; o.c = c; return o; }
[maxvertexcount(3)]
void SumGS(triangle ColourOut i[3], inout TriangleStream<ColourOut> s)
{
    float4 sum = i[0].c + i[1].c + i[2].c;
    for (int k = 0; k < 3; k++) {
        ColourOut o = i[k];
        o.c = sum;
        s.Append(o);
    }
}
float4 ColourPS(ColourOut i) : SV_Target { return i.c; }
technique ReadsEveryVertexOfThePrimitive < float4 Expected = {0.75, 1.5, 2.25, 3}; int2 Size = {2, 2}; NO_ES300; >
{ pass { SetVertexShader(CompileShader(vs_4_0, ColourVS())); SetGeometryShader(CompileShader(gs_4_0, SumGS()));
         SetPixelShader(CompileShader(ps_4_0, ColourPS())); } }

// SV_PrimitiveID into the GS, out of it to the pixel shader's SV_PrimitiveID and as a varying
struct IdOut { float4 pos : SV_Position; uint id : SV_PrimitiveID; nointerpolation uint twice : TEXCOORD1; };
[maxvertexcount(3)]
void IdGS(triangle QuadOut4 i[3], uint id : SV_PrimitiveID, inout TriangleStream<IdOut> s)
{
    for (int k = 0; k < 3; k++) {
        IdOut o;
        o.pos = i[k].pos;
        o.id = id;
        o.twice = id * 2 + 10;
        s.Append(o);
    }
}
float4 IdPS(uint id : SV_PrimitiveID, nointerpolation uint twice : TEXCOORD1) : SV_Target { return float4(id, twice, 0, 1); }
technique PrimitiveIdOfTheFirstTriangle < float4 Expected = {0, 10, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {0, 0}; NO_ES300; >
{ pass { GS_PASS(IdGS, IdPS); } }
technique PrimitiveIdOfTheSecondTriangle < float4 Expected = {1, 12, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 3}; NO_ES300; >
{ pass { GS_PASS(IdGS, IdPS); } }

// The first primitive becomes a strip of four vertices over the upper half of the target (y > 0 in
// Direct3D's clip space is the top); the second emits nothing: the lower half keeps the clear.
[maxvertexcount(4)]
void TopHalfGS(triangle QuadOut4 i[3], uint id : SV_PrimitiveID, inout TriangleStream<QuadOut4> s)
{
    if (id != 0)
        return;
    const float2 corners[4] = { float2(-1, 1), float2(1, 1), float2(-1, 0), float2(1, 0) };
    for (int k = 0; k < 4; k++) {
        QuadOut4 o;
        o.pos = float4(corners[k], 0.25, 1);
        o.uv = float2(k, 7);
        s.Append(o);
    }
    s.RestartStrip();
}
float4 StripPS(QuadOut4 i) : SV_Target { return float4(1, 2, i.uv.y, 1); }
technique StripCoversTheTopHalf < float4 Expected = {1, 2, 7, 1}; float ExpectedDepth = 0.25; int2 Size = {4, 4};
                                  int2 Pixel = {3, 1}; float Tolerance = 1e-5; NO_ES300; >
{ pass { GS_PASS(TopHalfGS, StripPS); } }
technique NothingEmittedBelow < float4 Expected = {-9, -9, -9, -9}; int2 Size = {4, 4}; int2 Pixel = {0, 3}; NO_ES300; >
{ pass { GS_PASS(TopHalfGS, StripPS); } }

// Two strips from one triangle: RestartStrip ends the first, so no triangle joins them
[maxvertexcount(6)]
void TwoStripsGS(triangle QuadOut4 i[3], uint id : SV_PrimitiveID, inout TriangleStream<QuadOut4> s)
{
    if (id != 0)
        return;
    const float2 corners[6] = { float2(-1, 1), float2(0, 1), float2(-1, 0), float2(0, -1), float2(1, -1), float2(1, 0) };
    for (int k = 0; k < 6; k++) {
        QuadOut4 o;
        o.pos = float4(corners[k], 0.5, 1);
        o.uv = float2(k < 3 ? 1 : 2, 0);
        s.Append(o);
        if (k == 2)
            s.RestartStrip();
    }
}
float4 StripIdPS(QuadOut4 i) : SV_Target { return float4(i.uv.x, 0, 0, 1); }
technique FirstStrip < float4 Expected = {1, 0, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {0, 0}; float Tolerance = 1e-5; NO_ES300; >
{ pass { GS_PASS(TwoStripsGS, StripIdPS); } }
technique SecondStrip < float4 Expected = {2, 0, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 3}; float Tolerance = 1e-5; NO_ES300; >
{ pass { GS_PASS(TwoStripsGS, StripIdPS); } }
technique NoTriangleBetweenTheStrips < float4 Expected = {-9, -9, -9, -9}; int2 Size = {4, 4}; int2 Pixel = {2, 1}; NO_ES300; >
{ pass { GS_PASS(TwoStripsGS, StripIdPS); } }
