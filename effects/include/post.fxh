/*
 * include/post.fxh -- full-screen quad helpers of the fxc post-processing demos
 *
 * Demos of "Creating Photorealistic and Non-Photorealistic Effects for Games"
 * (B. P. Evangelista, A. R. Silva, UFMG), post-processing part.
 * Include it after include/common.fxh.
 *
 * A `Draw=Buffer;` pass draws a quad whose POSITION is already in clip space
 * and whose TEXCOORD0 runs from (0,0) at the top-left to (1,1) at the
 * bottom-right corner. Direct3D 9 samples pixel centres at integer positions,
 * so, like FX Composer's Quad.fxh, the quad vertex shader adds half a texel of
 * the target being drawn (QuadTexOffset / target size) to the UVs; a host with
 * OpenGL-style pixel centres sets QuadTexOffset to 0.
 */

#ifndef FXC_DEMO_POST_FXH
#define FXC_DEMO_POST_FXH

float2 ViewportPixelSize : VIEWPORTPIXELSIZE
<
    string UIName = "Screen Size";
    string UIWidget = "None";
>;

float QuadTexOffset
<
    string UIName = "Texel Alignment Offset";
    string UIWidget = "None";
> = 0.5;

float4 ClearColor
<
    string UIName = "Background";
    string UIWidget = "Color";
> = {0.0, 0.0, 0.0, 1.0};

float ClearDepth
<
    string UIName = "Clear Depth";
    string UIWidget = "None";
> = 1.0;

struct QuadVertexOutput
{
    float4 Position : POSITION;
    float2 UV       : TEXCOORD0;
};

// Size of one texel of a target of ViewportRatio `ratio` (1.0 = full size).
float2 TexelSize(float ratio)
{
    return 1.0 / (ViewportPixelSize * ratio);
}

// `ratio` is the ViewportRatio of the render target this pass draws into.
QuadVertexOutput QuadVS(float4 Position : POSITION,
                        float2 UV       : TEXCOORD0,
                        uniform float ratio)
{
    QuadVertexOutput OUT;
    OUT.Position = float4(Position.xyz, 1.0);
    OUT.UV = UV + QuadTexOffset * TexelSize(ratio);
    return OUT;
}

// Copies a texture onto the bound target (used to filter photo.png instead of the scene).
float4 CopyPS(QuadVertexOutput IN, uniform sampler2D source) : COLOR0
{
    return float4(tex2D(source, IN.UV).rgb, 1.0);
}

#endif /* FXC_DEMO_POST_FXH */
