/*
 * procedural_square.fx -- Procedural Texture demo "C_ProceduralSquare"
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Procedural Textures" (analytical functions): the texture is an
 * algorithm instead of an image,
 *
 *   inside(u, v) = step(|u - cu|, s) * step(|v - cv|, s)
 *   color        = lerp(background, squareColor, inside)
 *
 * with (cu, cv) the square's centre and s its half size. The tiled variant
 * repeats the pattern with frac(coord * tiles) and replaces step() by a
 * smoothstep over one pixel's footprint (fwidth) against aliasing, the
 * procedural textures' main problem named in the lecture.
 *
 * Techniques
 *   Square        one square, hard edges (step)
 *   TiledSquares  repeated squares, anti-aliased edges (fwidth + smoothstep)
 */

#include "include/common.fxh"

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Square;";
> = 0.8;

float3 SquareColor
<
    string UIName = "Square Color";
    string UIWidget = "Color";
> = {0.9, 0.2, 0.1};

float3 BackgroundColor
<
    string UIName = "Background Color";
    string UIWidget = "Color";
> = {0.95, 0.9, 0.7};

float SquareHalfSize
<
    string UIName = "Square Half Size";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 0.5;
    float UIStep = 0.01;
> = 0.25;

float2 SquareCenter
<
    string UIName = "Square Center (u, v)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = {0.5, 0.5};

float Tiles
<
    string UIName = "Tiles per Unit";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 64.0;
    float UIStep = 1.0;
> = 8.0;

struct SquareVertex
{
    float4 HPosition : POSITION;
    float2 UV        : TEXCOORD0;
};

SquareVertex SquareVS(AppVertex IN)
{
    SquareVertex OUT;
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.UV = MeshUV(IN.UV);
    return OUT;
}

// 1 inside the square, 0 outside (hard edge).
float squareMask(float2 uv, float2 center, float halfSize)
{
    float2 inside = step(abs(uv - center), halfSize.xx);
    return inside.x * inside.y;
}

// Same, with the edge smoothed over `footprint`, the size of one pixel in uv units.
float squareMaskAA(float2 uv, float2 center, float halfSize, float2 footprint)
{
    float2 d = halfSize.xx - abs(uv - center);   // > 0 inside
    float2 inside = smoothstep(-0.5 * footprint, 0.5 * footprint, d);
    return inside.x * inside.y;
}

float4 SquarePS(SquareVertex IN) : COLOR0
{
    float mask = squareMask(IN.UV, SquareCenter, SquareHalfSize);
    return float4(lerp(BackgroundColor, SquareColor, mask), 1.0);
}

float4 TiledSquaresPS(SquareVertex IN) : COLOR0
{
    float2 scaled = IN.UV * Tiles;
    float2 cell = frac(scaled);
    // fwidth of the continuous coordinate: frac() jumps at cell borders
    float2 footprint = max(fwidth(scaled), 1.0e-5);
    float mask = squareMaskAA(cell, SquareCenter, SquareHalfSize, footprint);
    return float4(lerp(BackgroundColor, SquareColor, mask), 1.0);
}

technique Square
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 SquareVS();
        PixelShader = compile ps_3_0 SquarePS();
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique TiledSquares
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 SquareVS();
        PixelShader = compile ps_3_0 TiledSquaresPS();
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
