// Shared by every case file of the conformance suite (docs/conformance.md).
//
// QuadVS / QuadVS4 pass the full-screen quad through: POSITION in Direct3D clip space and
// TEXCOORD0 = (u, v), (0, 0) at the top-left corner.  A case's pass is written with one of the
// macros below: PS3(f) compiles f as ps_3_0 (with vs_3_0), PS4(f) as ps_4_0, PS5(f) as ps_5_0.

struct QuadOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };

QuadOut QuadVS(float4 pos : POSITION, float2 uv : TEXCOORD0)
{
    QuadOut o;
    o.pos = pos;
    o.uv = uv;
    return o;
}

struct QuadOut4 { float4 pos : SV_Position; float2 uv : TEXCOORD0; };

QuadOut4 QuadVS4(float4 pos : POSITION, float2 uv : TEXCOORD0)
{
    QuadOut4 o;
    o.pos = pos;
    o.uv = uv;
    return o;
}

#define PS3(f) VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 f()
#define PS4(f) SetVertexShader(CompileShader(vs_4_0, QuadVS4())); SetPixelShader(CompileShader(ps_4_0, f()))
#define PS5(f) SetVertexShader(CompileShader(vs_5_0, QuadVS4())); SetPixelShader(CompileShader(ps_5_0, f()))
