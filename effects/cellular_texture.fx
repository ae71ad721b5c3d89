/*
 * cellular_texture.fx -- Cellular Texture demo (Worley, 96)
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Procedural Textures":
 *
 *   F_n(x) = distance from x to the n-th closest feature point,  F_n(x) <= F_{n+1}(x)
 *
 * Space (here the texture coordinate times Cells) is cut into unit cells;
 * each cell holds one feature point at  cell + 0.5 + Jitter * (hash(cell) - 0.5).
 * The hash is the permutation polynomial P(x) = (34 x^2 + x) mod 289 applied
 * as P(P(X) + Y), the integer cell coordinates wrapped modulo Cells so the
 * pattern tiles across the u = 0 / u = 1 seam. F1 and F2 are found by
 * visiting the 5 x 5 neighbouring cells and keeping the two smallest
 * distances (F1 is exact for any Jitter in 0..1: F1 <= sqrt(2) < 2, the
 * least distance to a cell outside the block; F2 is missed only in very rare
 * point configurations).
 *
 *   colour = lerp(ColorNear, ColorFar, saturate(F * RANGE_SCALE[mode] * Contrast))
 *
 * (RANGE_SCALE brings each feature's usual range -- F1 ~ 0..0.8,
 *  F2 ~ 0..1.3, F2 - F1 ~ 0..0.8 -- to about 0..1)
 *
 * Techniques
 *   WorleyF1         F1: distance to the nearest feature point (spots)
 *   WorleyF2         F2: distance to the second nearest point
 *   WorleyF2MinusF1  F2 - F1: zero on the cell borders (cracked / cellular look)
 */

#include "include/common.fxh"

#define WORLEY_F1       0
#define WORLEY_F2       1
#define WORLEY_F2_F1    2
#define SEARCH_RADIUS   2

static const float RANGE_SCALE[3] = { 1.0, 0.65, 1.0 };

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=WorleyF2MinusF1;";
> = 0.8;

float Cells
<
    string UIName = "Cells per Texture";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 64.0;
    float UIStep = 1.0;
> = 12.0;

float Jitter
<
    string UIName = "Feature Point Jitter";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 1.0;

float Contrast
<
    string UIName = "Contrast";
    string UIWidget = "slider";
    float UIMin = 0.1;
    float UIMax = 8.0;
    float UIStep = 0.05;
> = 1.3;

float3 ColorNear
<
    string UIName = "Color at F = 0";
    string UIWidget = "Color";
> = {0.05, 0.10, 0.25};

float3 ColorFar
<
    string UIName = "Color at F * Contrast = 1";
    string UIWidget = "Color";
> = {0.95, 0.85, 0.55};

/* ---------------------------------------------------------------------- */
/* Hash                                                                    */
/* ---------------------------------------------------------------------- */

float mod289(float x)
{
    return x - floor(x * (1.0 / 289.0)) * 289.0;
}

float permute(float x)
{
    x = mod289(x);
    return mod289((34.0 * x + 1.0) * x);
}

// Two pseudo-random numbers in [0, 1) for an integer cell.
float2 cellHash(float2 cell)
{
    float h = permute(permute(cell.x) + cell.y);
    float h2 = permute(h + 53.0);
    return float2(h, h2) * (1.0 / 289.0);
}

// F1 in .x, F2 in .y
float2 worley(float2 p, float cellsPerTile)
{
    float2 baseCell = floor(p);
    float f1 = 1.0e4;
    float f2 = 1.0e4;

    [loop]
    for (int j = -SEARCH_RADIUS; j <= SEARCH_RADIUS; j++)
    {
        [unroll]
        for (int i = -SEARCH_RADIUS; i <= SEARCH_RADIUS; i++)
        {
            float2 cell = baseCell + float2(i, j);
            // wrap the cell index so the texture tiles
            float2 wrapped = cell - floor(cell / cellsPerTile) * cellsPerTile;
            float2 feature = cell + 0.5 + Jitter * (cellHash(wrapped) - 0.5);
            float d = distance(p, feature);
            // keep the two smallest distances
            f2 = min(f2, max(f1, d));
            f1 = min(f1, d);
        }
    }
    return float2(f1, f2);
}

/* ---------------------------------------------------------------------- */
/* Shaders                                                                 */
/* ---------------------------------------------------------------------- */

struct CellVertex
{
    float4 HPosition : POSITION;
    float2 UV        : TEXCOORD0;
};

CellVertex CellVS(AppVertex IN)
{
    CellVertex OUT;
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.UV = MeshUV(IN.UV);
    return OUT;
}

float4 CellPS(CellVertex IN, uniform int mode) : COLOR0
{
    float cellsPerTile = max(floor(Cells + 0.5), 1.0);
    float2 F = worley(IN.UV * cellsPerTile, cellsPerTile);

    float value;
    if (mode == WORLEY_F1)
        value = F.x;
    else if (mode == WORLEY_F2)
        value = F.y;
    else
        value = F.y - F.x;

    value *= RANGE_SCALE[mode];
    return float4(lerp(ColorNear, ColorFar, saturate(value * Contrast)), 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique WorleyF1
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 CellVS();
        PixelShader = compile ps_3_0 CellPS(WORLEY_F1);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique WorleyF2
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 CellVS();
        PixelShader = compile ps_3_0 CellPS(WORLEY_F2);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique WorleyF2MinusF1
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 CellVS();
        PixelShader = compile ps_3_0 CellPS(WORLEY_F2_F1);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
