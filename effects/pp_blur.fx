/*
 * pp_blur.fx -- Post-processing demo "G_ppBlur"
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Filters": blur by convolution with the 3 x 3 box kernel
 *
 *       | .11 .11 .11 |
 *   K = | .11 .11 .11 |      (1/9 each),  G(x,y) = sum_ij K(i,j) F(x+i, y+j)
 *       | .11 .11 .11 |
 *
 * complexity O(n^2) taps per pixel for an n x n kernel. The kernel is
 * separable, K = k^T k with k = (1/3, 1/3, 1/3), so two simpler passes --
 * horizontal blur into a render target, then vertical blur of that target --
 * give the same image with O(n) taps. The Gaussian variant uses the weights
 * w_i = exp(-i^2 / (2 sigma^2)) / sum_j w_j over 9 taps per direction.
 *
 * Techniques
 *   Box3x3             one pass, 9 taps
 *   SeparableBox       horizontal then vertical 3-tap box (same result as Box3x3)
 *   SeparableGaussian  horizontal then vertical 9-tap Gaussian
 */

#include "include/common.fxh"
#include "include/post.fxh"

#define KERNEL_BOX      0
#define KERNEL_GAUSSIAN 1
#define GAUSS_RADIUS    4

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=SeparableBox;";
> = 0.8;

float BlurWidth
<
    string UIName = "Tap Spacing (texels)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 8.0;
    float UIStep = 0.1;
> = 1.0;

float BlurSigma
<
    string UIName = "Gaussian Sigma (taps)";
    string UIWidget = "slider";
    float UIMin = 0.5;
    float UIMax = 4.0;
    float UIStep = 0.05;
> = 2.0;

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

texture BlurTexture : RENDERCOLORTARGET
<
    float2 ViewportRatio = {1.0, 1.0};
    int MipLevels = 1;
    string Format = "A8R8G8B8";
    string UIWidget = "None";
>;

sampler2D BlurSampler = sampler_state
{
    Texture = <BlurTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

/* ---------------------------------------------------------------------- */
/* Shaders                                                                 */
/* ---------------------------------------------------------------------- */

static const float2 BOX_OFFSETS[9] =
{
    float2(-1.0, -1.0), float2(0.0, -1.0), float2(1.0, -1.0),
    float2(-1.0,  0.0), float2(0.0,  0.0), float2(1.0,  0.0),
    float2(-1.0,  1.0), float2(0.0,  1.0), float2(1.0,  1.0)
};

// One pass: G = sum K(i,j) F(x+i, y+j) with K = 1/9.
float4 Box3x3PS(QuadVertexOutput IN) : COLOR0
{
    float2 texel = TexelSize(1.0) * BlurWidth;
    float3 sum = 0.0;
    [unroll]
    for (int i = 0; i < 9; i++)
        sum += tex2D(SceneSampler, IN.UV + BOX_OFFSETS[i] * texel).rgb;
    return float4(sum / 9.0, 1.0);
}

// One direction of a separable kernel: horizontal, or vertical when `vertical`.
float4 SeparablePS(QuadVertexOutput IN,
                   uniform sampler2D source,
                   uniform bool vertical,
                   uniform int kernelType) : COLOR0
{
    float2 direction = vertical ? float2(0.0, 1.0) : float2(1.0, 0.0);
    float2 tapStep = direction * TexelSize(1.0) * BlurWidth;
    float3 sum = 0.0;
    float weightSum = 0.0;
    if (kernelType == KERNEL_BOX)
    {
        [unroll]
        for (int i = -1; i <= 1; i++)
        {
            sum += tex2D(source, IN.UV + tapStep * i).rgb;
            weightSum += 1.0;
        }
    }
    else
    {
        float twoSigma2 = 2.0 * BlurSigma * BlurSigma;
        [unroll]
        for (int i = -GAUSS_RADIUS; i <= GAUSS_RADIUS; i++)
        {
            float w = exp(-(float)(i * i) / twoSigma2);
            sum += w * tex2D(source, IN.UV + tapStep * i).rgb;
            weightSum += w;
        }
    }
    return float4(sum / weightSum, 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique Box3x3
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
        "Pass=Blur;";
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

    pass Blur
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 Box3x3PS();
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique SeparableBox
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
        "Pass=BlurH;"
        "Pass=BlurV;";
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

    pass BlurH
    <
        string Script =
            "RenderColorTarget0=BlurTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 SeparablePS(SceneSampler, false, KERNEL_BOX);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass BlurV
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 SeparablePS(BlurSampler, true, KERNEL_BOX);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique SeparableGaussian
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
        "Pass=BlurH;"
        "Pass=BlurV;";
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

    pass BlurH
    <
        string Script =
            "RenderColorTarget0=BlurTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 SeparablePS(SceneSampler, false, KERNEL_GAUSSIAN);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass BlurV
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 SeparablePS(BlurSampler, true, KERNEL_GAUSSIAN);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
