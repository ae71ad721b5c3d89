// DX10 objects: Texture2D + SamplerState pairs, methods, SV_ semantics, MRT and depth output
cbuffer PerFrame { float4x4 ViewProj; float Time; };
Texture2D<float4> Albedo;
Texture2D ShadowMap;
SamplerState Linear { Filter = MIN_MAG_MIP_LINEAR; AddressU = Wrap; AddressV = Wrap; };
SamplerComparisonState Shadow { Filter = COMPARISON_MIN_MAG_MIP_LINEAR; ComparisonFunc = LESS; };

struct VSOut { float4 pos : SV_Position; float2 uv : TEXCOORD0; nointerpolation uint id : TEXCOORD1; };
struct PSOut { float4 color : SV_Target0; float4 extra : SV_Target1; float depth : SV_Depth; };

VSOut VS(float3 p : POSITION, float2 uv : TEXCOORD0, uint vid : SV_VertexID)
{
    VSOut o;
    o.pos = mul(float4(p, 1), ViewProj);
    o.uv = uv;
    o.id = vid;
    return o;
}

PSOut PS(VSOut i, bool front : SV_IsFrontFace)
{
    PSOut o;
    float4 a = Albedo.Sample(Linear, i.uv) + Albedo.SampleLevel(Linear, i.uv, 0);
    float lit = ShadowMap.SampleCmpLevelZero(Shadow, i.uv, 0.5);
    float4 texel = Albedo.Load(int3(i.pos.xy, 0));
    o.color = front ? a * lit : texel;
    o.extra = float4(i.id & 3, Time, 0, 1);
    o.depth = i.pos.z;
    return o;
}

technique10 T10
{
    pass P0
    {
        SetVertexShader(CompileShader(vs_4_0, VS()));
        SetGeometryShader(NULL);
        SetPixelShader(CompileShader(ps_4_0, PS()));
    }
}
