// A small effect that touches every stage; the CI fuzzer cuts it at every offset.
#include "small.fxh"
#if defined(SCALE) && SCALE > 1
float Gain < string UIName = "Gain"; > = 0.5;
#endif
texture Tex;
sampler2D Samp = sampler_state { Texture = <Tex>; MinFilter = Linear; AddressU = Wrap; };
struct V { float4 pos : POSITION; float2 uv : TEXCOORD0; float3 n : TEXCOORD1; };
V VS(float4 p : POSITION, float3 n : NORMAL, float2 uv : TEXCOORD0) {
    V o;
    o.pos = mul(p, WorldViewProj);
    o.uv = uv * SCALE;
    o.n = normalize(n);
    return o;
}
float4 PS(V i, uniform bool tint) : COLOR0 {
    float3 c = tex2D(Samp, i.uv).rgb;
    for (int k = 0; k < 2; k++)
        c = lerp(c, i.n * 0.5 + 0.5, Gain);
    if (tint) c.r = saturate(c.r * 1.5);
    return float4(c, 1);
}
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(true); ZEnable = true; } }
