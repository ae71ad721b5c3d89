// Direct3D 10's resource indexing operators, each the Load of the same texel: T[location] (mip
// level 0), T.mips[mip][location], with unsigned, signed and float locations (a float truncated as
// HLSL converts it; a pixel's SV_Position exactly), on 1D (a 2D texture of height 1 on es300), 2D,
// 2D array, 3D and integer textures; the texel's components swizzled and indexed.  Buffer and
// Texture2DMS, which GLSL ES 3.00 lacks, are in tests/test_resource_indexing.py.
Texture1D Row;
Texture2D Grid;
Texture2DArray Layers;
Texture3D Volume;
Texture2D<int4> IntGrid;
Texture2D<float> RedGrid;
uint Mip = 1;

struct VSOut { float4 pos : SV_Position; float2 uv : TEXCOORD0; };

VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv; return o; }

float4 PS(VSOut i) : SV_Target
{
    uint2 texel = uint2(i.pos.xy);
    float4 a = Grid[texel] + Grid.mips[Mip][texel / 2] + Grid[i.pos.xy] + Grid[i.uv * 4];
    a += Row[texel.x] + Row.mips[1][1] + Layers[uint3(texel, 2)] + Layers.mips[Mip][int3(1, 1, 0)];
    a += Volume[uint3(1, 2, 3)] + Volume.mips[2][uint3(0, 0, 0)];
    int4 n = IntGrid[texel] + IntGrid.mips[1][texel].yxzw;
    float r = RedGrid[texel] + Grid[texel].g + Grid.mips[1][texel][2];
    return a + n + r;
}

technique11 Indexing
{
    pass P0 { SetVertexShader(CompileShader(vs_5_0, VS())); SetPixelShader(CompileShader(ps_5_0, PS())); }
}
