/*
 * pp_laplace.fx -- Post-processing demo "H_ppLaplace" (edge detection)
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Filters": edge detection by convolution with the Laplacian kernel
 *
 *       |  0 -1  0 |
 *   K = | -1  4 -1 |      G(x,y) = sum_ij K(i,j) F(x+i, y+j)
 *       |  0 -1  0 |
 *
 * The response is zero on flat regions and large across edges; |G| * gain is
 * shown (as YIQ luma when GrayEdges is set). The 8-neighbour Laplacian
 * (-1 around, 8 in the centre) and Laplacian sharpening F + k G are variants.
 *
 * Techniques
 *   Laplacian    4-neighbour kernel (the lecture's)
 *   Laplacian8   8-neighbour kernel
 *   Sharpen      F + SharpenAmount * G (4-neighbour)
 */

#include "include/common.fxh"
#include "include/post.fxh"

#define LAPLACE_4  0
#define LAPLACE_8  1
#define SHARPEN    2

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=Laplacian;";
> = 0.8;

float EdgeGain
<
    string UIName = "Edge Gain";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 16.0;
    float UIStep = 0.1;
> = 4.0;

float SharpenAmount
<
    string UIName = "Sharpen Amount";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 4.0;
    float UIStep = 0.05;
> = 1.0;

float TexelSpacing
<
    string UIName = "Kernel Spacing (texels)";
    string UIWidget = "slider";
    float UIMin = 0.5;
    float UIMax = 4.0;
    float UIStep = 0.1;
> = 1.0;

bool GrayEdges
<
    string UIName = "Gray Edges";
> = true;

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
    MinFilter = Point;
    MagFilter = Point;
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

/* ---------------------------------------------------------------------- */
/* Shaders                                                                 */
/* ---------------------------------------------------------------------- */

static const float2 KERNEL_OFFSETS[9] =
{
    float2(-1.0, -1.0), float2(0.0, -1.0), float2(1.0, -1.0),
    float2(-1.0,  0.0), float2(0.0,  0.0), float2(1.0,  0.0),
    float2(-1.0,  1.0), float2(0.0,  1.0), float2(1.0,  1.0)
};

static const float LAPLACIAN4[9] =
{
     0.0, -1.0,  0.0,
    -1.0,  4.0, -1.0,
     0.0, -1.0,  0.0
};

static const float LAPLACIAN8[9] =
{
    -1.0, -1.0, -1.0,
    -1.0,  8.0, -1.0,
    -1.0, -1.0, -1.0
};

float4 LaplacePS(QuadVertexOutput IN, uniform int mode) : COLOR0
{
    float2 texel = TexelSize(1.0) * TexelSpacing;
    float3 response = 0.0;
    [unroll]
    for (int i = 0; i < 9; i++)
    {
        float k = (mode == LAPLACE_8) ? LAPLACIAN8[i] : LAPLACIAN4[i];
        response += k * tex2D(SceneSampler, IN.UV + KERNEL_OFFSETS[i] * texel).rgb;
    }

    float3 result;
    if (mode == SHARPEN)
    {
        float3 c = tex2D(SceneSampler, IN.UV).rgb;
        result = c + SharpenAmount * response;
    }
    else
    {
        result = abs(response) * EdgeGain;
        if (GrayEdges)
            result = lumaYIQ(result).xxx;
    }
    return float4(saturate(result), 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique Laplacian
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
        "Pass=Edges;";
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

    pass Edges
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 LaplacePS(LAPLACE_4);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique Laplacian8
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
        "Pass=Edges;";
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

    pass Edges
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 LaplacePS(LAPLACE_8);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique Sharpen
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
        "Pass=Edges;";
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

    pass Edges
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 LaplacePS(SHARPEN);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
