// Gather: textureGather where the dialect has it (GL_ARB_texture_gather on glsl330); on es300 the
// footprint's four texels read with texelFetch, the sampler's address modes (each of the five,
// per axis, after the offset) and border colour written into the shader; a Texture2DArray's
// slice, an integer texture
Texture2D Grid;
Texture2DArray Slices;
Texture2D<int4> IntGrid;
SamplerState WrapBorder { Filter = MIN_MAG_MIP_POINT; AddressU = WRAP; AddressV = BORDER; BorderColor = float4(0.5, 0.25, 0.75, 1); };
SamplerState MirrorMirrorOnce { AddressU = MIRROR; AddressV = MIRROR_ONCE; };
SamplerState Defaults;

struct VSOut { float4 pos : SV_Position; float2 uv : TEXCOORD0; };

VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv; return o; }

float4 PS(VSOut i) : SV_Target
{
    float4 g = Grid.Gather(WrapBorder, i.uv) + Grid.Gather(MirrorMirrorOnce, i.uv, int2(1, -2));
    float4 s = Slices.Gather(Defaults, float3(i.uv, 1.5), int2(-1, 0));
    int4 n = IntGrid.Gather(MirrorMirrorOnce, i.uv);
    return g + s + n;
}

technique T { pass P0 { SetVertexShader(CompileShader(vs_5_0, VS())); SetPixelShader(CompileShader(ps_5_0, PS())); } }
