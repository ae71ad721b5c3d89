// Textures and samplers as function parameters, resource arrays, local resources: each call
// specialised for the globals it is given (one GLSL combined sampler per pair), transitively
Texture2D T0;
Texture2D T1;
Texture2D Layers[3];
SamplerState S;
SamplerState Point { Filter = MIN_MAG_MIP_POINT; };
SamplerState Samplers[2];
SamplerComparisonState Shadow { ComparisonFunc = LESS; };
static const int Last = 2;

float4 blur(Texture2D t, SamplerState s, float2 uv)
{
    return t.Sample(s, uv) * 0.5 + t.Sample(s, uv + 0.01) * 0.5;
}

float shade(Texture2D depth, SamplerComparisonState c, float3 p)
{
    return depth.SampleCmpLevelZero(c, p.xy, p.z);
}

// passes its resources on; reads through the indexing operators and the queries
float4 both(Texture2D t, SamplerState s, float2 uv)
{
    uint w, h, levels;
    t.GetDimensions(0, w, h, levels);
    return blur(t, s, uv) + t[uint2(1, 2)] + t.mips[1][uint2(0, 0)] + t.SampleLevel(s, uv, 1)
        + float4(w, h, levels, 0);
}

float4 layer(Texture2D all[3], float2 uv) { return all[1].Sample(Samplers[1], uv); }

void VS(float4 p : POSITION, out float4 o : SV_Position, inout float2 uv : TEXCOORD0) { o = p; }

float4 PS(float2 uv : TEXCOORD0) : SV_Target
{
    Texture2D local = T1;
    return blur(T0, S, uv) + blur(local, Point, uv) + Layers[Last].Sample(S, uv) + layer(Layers, uv)
        + shade(T0, Shadow, float3(uv, 0.5)) + both(Layers[0], Samplers[0], uv);
}

technique10 Parameters
{
    pass P0
    {
        SetVertexShader(CompileShader(vs_4_0, VS()));
        SetPixelShader(CompileShader(ps_4_0, PS()));
    }
}
