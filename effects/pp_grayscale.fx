/*
 * pp_grayscale.fx -- Post-processing demo "F_ppCinza" (grayscale conversion)
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Radiometric Transformations" (grayscale conversion):
 *
 *   considering the HSV colour space:
 *     Gray = V = (R + G + B) / 3                      (average)
 *     Gray = V = Max(R, G, B)                         (HSV value)
 *   considering the human perception (YIQ, the NTSC signal):
 *     Gray = Y = R * 0.299 + G * 0.587 + B * 0.114
 *
 * Techniques
 *   Average   (R + G + B) / 3
 *   MaxValue  max(R, G, B)   (the V of HSV)
 *   LumaYIQ   0.299 R + 0.587 G + 0.114 B
 */

#include "include/common.fxh"
#include "include/post.fxh"

#define GRAY_AVERAGE 0
#define GRAY_MAX     1
#define GRAY_LUMA    2

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=LumaYIQ;";
> = 0.8;

float Amount
<
    string UIName = "Desaturation Amount";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 1.0;

bool UsePhoto
<
    string UIName = "Filter photo.png instead of the scene";
> = true;

texture PhotoTexture
<
    string ResourceName = "textures/photo.png";
    string ResourceType = "2D";
    string UIName = "Photo";
>;

sampler2D PhotoSampler = sampler_state
{
    Texture = <PhotoTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Clamp;
    AddressV = Clamp;
};

texture SceneTexture : RENDERCOLORTARGET
<
    float2 ViewportRatio = {1.0, 1.0};
    int MipLevels = 1;
    string Format = "A8R8G8B8";
    string UIWidget = "None";
>;

sampler2D SceneSampler = sampler_state
{
    Texture = <SceneTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

texture SceneDepth : RENDERDEPTHSTENCILTARGET
<
    float2 ViewportRatio = {1.0, 1.0};
    string Format = "D24S8";
    string UIWidget = "None";
>;

float grayAverage(float3 c)
{
    return (c.r + c.g + c.b) / 3.0;
}

float grayMax(float3 c)
{
    return max(c.r, max(c.g, c.b));
}

float4 GrayPS(QuadVertexOutput IN, uniform int mode) : COLOR0
{
    float3 c = tex2D(SceneSampler, IN.UV).rgb;
    float gray;
    if (mode == GRAY_AVERAGE)
        gray = grayAverage(c);
    else if (mode == GRAY_MAX)
        gray = grayMax(c);
    else
        gray = lumaYIQ(c);
    return float4(lerp(c, gray.xxx, Amount), 1.0);
}

technique Average
<
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=SceneDepth;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "LoopByCount=UsePhoto;"
            "Pass=LoadPhoto;"
        "LoopEnd=;"
        "Pass=Gray;";
>
{
    pass LoadPhoto
    <
        string Script =
            "RenderColorTarget0=SceneTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 CopyPS(PhotoSampler);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass Gray
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 GrayPS(GRAY_AVERAGE);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique MaxValue
<
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=SceneDepth;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "LoopByCount=UsePhoto;"
            "Pass=LoadPhoto;"
        "LoopEnd=;"
        "Pass=Gray;";
>
{
    pass LoadPhoto
    <
        string Script =
            "RenderColorTarget0=SceneTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 CopyPS(PhotoSampler);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass Gray
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 GrayPS(GRAY_MAX);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique LumaYIQ
<
    string Script =
        "RenderColorTarget0=SceneTexture;"
        "RenderDepthStencilTarget=SceneDepth;"
        "ClearSetColor=ClearColor;"
        "ClearSetDepth=ClearDepth;"
        "Clear=Color;"
        "Clear=Depth;"
        "ScriptExternal=color;"
        "LoopByCount=UsePhoto;"
            "Pass=LoadPhoto;"
        "LoopEnd=;"
        "Pass=Gray;";
>
{
    pass LoadPhoto
    <
        string Script =
            "RenderColorTarget0=SceneTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 CopyPS(PhotoSampler);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass Gray
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 GrayPS(GRAY_LUMA);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
