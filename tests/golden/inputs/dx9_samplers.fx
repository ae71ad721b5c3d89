// DX9 samplers, every tex* form, alpha test as a discard, a uniform bound by compile
float4x4 WorldViewProj : WorldViewProjection;
texture DiffuseTex < string ResourceName = "a.png"; >;
texture EnvTex < string ResourceType = "CUBE"; >;
texture VolumeTex < string ResourceType = "3D"; >;
sampler2D Diffuse = sampler_state { Texture = <DiffuseTex>; MinFilter = Linear; MagFilter = Linear; MipFilter = Linear; };
samplerCUBE Env = sampler_state { Texture = <EnvTex>; };
sampler Volume = sampler_state { Texture = <VolumeTex>; };

struct VOut { float4 pos : POSITION; float2 uv : TEXCOORD0; float3 dir : TEXCOORD1; };

VOut VS(float4 p : POSITION, float2 uv : TEXCOORD0, float3 n : NORMAL)
{
    VOut o;
    o.pos = mul(p, WorldViewProj);
    o.uv = uv;
    o.dir = n;
    return o;
}

float4 PS(VOut i, uniform float lod) : COLOR0
{
    float4 c = tex2D(Diffuse, i.uv);
    c += tex2Dlod(Diffuse, float4(i.uv, 0, lod));
    c += tex2Dbias(Diffuse, float4(i.uv, 0, 1));
    c += tex2Dproj(Diffuse, float4(i.uv, 0, 2));
    c += tex2Dgrad(Diffuse, i.uv, ddx(i.uv), ddy(i.uv));
    c += texCUBE(Env, i.dir);
    c += tex3D(Volume, i.dir);
    clip(c.a - 0.1);
    return c;
}

technique T
{
    pass P0
    {
        VertexShader = compile vs_3_0 VS();
        PixelShader = compile ps_3_0 PS(2.0);
        AlphaTestEnable = true;
        AlphaFunc = Greater;
        AlphaRef = 128;
    }
}
