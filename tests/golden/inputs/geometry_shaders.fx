// Geometry shaders: every input primitive and output stream, SV_PrimitiveID, a helper that emits.
// es300 has no geometry shaders (tests/test_geometry_shaders.py checks the error).
float4x4 WorldViewProjection : WorldViewProjection;
float Size = 0.05;

struct V { float4 pos : SV_Position; float2 uv : TEXCOORD0; };
struct F { float4 pos : SV_Position; float2 uv : TEXCOORD0; nointerpolation int id : TEXCOORD1; };

V VS(float4 p : POSITION, float2 uv : TEXCOORD0) { V o; o.pos = mul(p, WorldViewProjection); o.uv = uv; return o; }

[maxvertexcount(3)]
void PassThrough(triangle V i[3], inout TriangleStream<V> s)
{
    for (int k = 0; k < 3; k++)
        s.Append(i[k]);
    s.RestartStrip();
}

[maxvertexcount(4)]
void Sprite(point V i[1], uint prim : SV_PrimitiveID, inout TriangleStream<F> s)
{
    static const float2 corners[4] = { float2(-1, 1), float2(1, 1), float2(-1, -1), float2(1, -1) };
    for (int k = 0; k < 4; k++) {
        F f;
        f.pos = i[0].pos + float4(corners[k] * Size, 0, 0);
        f.uv = corners[k] * 0.5 + 0.5;
        f.id = prim;
        s.Append(f);
    }
}

void Emit(inout LineStream<V> s, V a, float2 shift)
{
    a.pos.xy += shift * a.pos.w;
    s.Append(a);
}

[maxvertexcount(4)]
void Outline(line V i[2], inout LineStream<V> s)
{
    Emit(s, i[0], float2(0, 0));
    Emit(s, i[1], float2(0, 0));
    s.RestartStrip();
    Emit(s, i[0], float2(0.01, 0));
    Emit(s, i[1], float2(0.01, 0));
}

[maxvertexcount(3)]
void Adjacent(triangleadj V i[6], inout PointStream<V> s)
{
    s.Append(i[1]);
    s.Append(i[3]);
    s.Append(i[5]);
}

float4 PS(V i) : SV_Target { return float4(i.uv, 0, 1); }
float4 SpritePS(F f) : SV_Target { return float4(f.uv, f.id, 1); }

technique10 Triangles { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(CompileShader(gs_4_0, PassThrough()));
                                  SetPixelShader(CompileShader(ps_4_0, PS())); } }
technique10 Sprites { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(CompileShader(gs_4_0, Sprite()));
                                SetPixelShader(CompileShader(ps_4_0, SpritePS())); } }
technique10 Lines { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(CompileShader(gs_4_1, Outline()));
                              SetPixelShader(CompileShader(ps_4_0, PS())); } }
technique10 Adjacency { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetGeometryShader(CompileShader(gs_4_0, Adjacent()));
                                  SetPixelShader(CompileShader(ps_4_0, PS())); } }
