/*
 * bloom.fx -- Post-processing demo "I_Bloom"
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Bloom": simulate the light expanding over bright surfaces (lights,
 * reflections), a composed effect of several passes and auxiliary targets.
 *
 *   1. bright pass   B = saturate((F - Threshold) / (1 - Threshold))
 *   2. down-sample   D = B reduced to 1/4 x 1/4 (each texel the mean of 4 x 4,
 *                        four bilinear taps at the corners of the block centre)
 *   3. blur          separable Gaussian on D, horizontal then vertical,
 *                    w_i = exp(-i^2 / (2 sigma^2)) / sum_j w_j, 9 taps each
 *   4. combine       bloom = sat(G, BloomSaturation) * BloomIntensity
 *                    base  = sat(F, BaseSaturation)  * BaseIntensity
 *                    out   = base * (1 - saturate(bloom)) + bloom
 *                    sat(c, s) = lerp(luma(c), c, s), luma = YIQ Y
 *
 * Techniques
 *   Bloom      the whole chain
 *   BloomOnly  the same chain, showing only the blurred bright pass
 */

#include "include/common.fxh"
#include "include/post.fxh"

#define DOWNSAMPLE_RATIO 0.25
#define GAUSS_RADIUS     4

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=Bloom;";
> = 0.8;

/* ---------------------------------------------------------------------- */
/* Tweakables                                                              */
/* ---------------------------------------------------------------------- */

float BloomThreshold
<
    string UIName = "Bright-Pass Threshold";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 0.99;
    float UIStep = 0.01;
> = 0.6;

float BlurWidth
<
    string UIName = "Blur Tap Spacing (small texels)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 4.0;
    float UIStep = 0.05;
> = 1.0;

float BlurSigma
<
    string UIName = "Blur Sigma (taps)";
    string UIWidget = "slider";
    float UIMin = 0.5;
    float UIMax = 4.0;
    float UIStep = 0.05;
> = 2.5;

float BloomIntensity
<
    string UIName = "Bloom Intensity";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 4.0;
    float UIStep = 0.01;
> = 1.25;

float BaseIntensity
<
    string UIName = "Base Intensity";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 2.0;
    float UIStep = 0.01;
> = 1.0;

float BloomSaturation
<
    string UIName = "Bloom Saturation";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 2.0;
    float UIStep = 0.01;
> = 1.0;

float BaseSaturation
<
    string UIName = "Base Saturation";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 2.0;
    float UIStep = 0.01;
> = 1.0;

bool UsePhoto
<
    string UIName = "Filter photo.png instead of the scene";
> = true;

/* ---------------------------------------------------------------------- */
/* Textures and render targets                                             */
/* ---------------------------------------------------------------------- */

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

texture BrightTexture : RENDERCOLORTARGET
<
    float2 ViewportRatio = {1.0, 1.0};
    int MipLevels = 1;
    string Format = "A8R8G8B8";
    string UIWidget = "None";
>;

sampler2D BrightSampler = sampler_state
{
    Texture = <BrightTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

texture DownTexture : RENDERCOLORTARGET
<
    float2 ViewportRatio = {0.25, 0.25};
    int MipLevels = 1;
    string Format = "A8R8G8B8";
    string UIWidget = "None";
>;

sampler2D DownSampler = sampler_state
{
    Texture = <DownTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

texture BlurHTexture : RENDERCOLORTARGET
<
    float2 ViewportRatio = {0.25, 0.25};
    int MipLevels = 1;
    string Format = "A8R8G8B8";
    string UIWidget = "None";
>;

sampler2D BlurHSampler = sampler_state
{
    Texture = <BlurHTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

texture BlurVTexture : RENDERCOLORTARGET
<
    float2 ViewportRatio = {0.25, 0.25};
    int MipLevels = 1;
    string Format = "A8R8G8B8";
    string UIWidget = "None";
>;

sampler2D BlurVSampler = sampler_state
{
    Texture = <BlurVTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

texture DownDepth : RENDERDEPTHSTENCILTARGET
<
    float2 ViewportRatio = {0.25, 0.25};
    string Format = "D24S8";
    string UIWidget = "None";
>;

/* ---------------------------------------------------------------------- */
/* Shaders                                                                 */
/* ---------------------------------------------------------------------- */

float3 adjustSaturation(float3 color, float saturation)
{
    float grey = lumaYIQ(color);
    return lerp(grey.xxx, color, saturation);
}

// 1. bright pass (full size)
float4 BrightPassPS(QuadVertexOutput IN) : COLOR0
{
    float3 c = tex2D(SceneSampler, IN.UV).rgb;
    return float4(saturate((c - BloomThreshold) / (1.0 - BloomThreshold)), 1.0);
}

// 2. down-sample: IN.UV is the centre of a 4 x 4 block of full-size texels;
//    each bilinear tap at (+-1, +-1) texels averages one 2 x 2 quarter of it
float4 DownSamplePS(QuadVertexOutput IN) : COLOR0
{
    float2 texel = TexelSize(1.0);
    float3 sum = tex2D(BrightSampler, IN.UV + float2(-1.0, -1.0) * texel).rgb;
    sum += tex2D(BrightSampler, IN.UV + float2( 1.0, -1.0) * texel).rgb;
    sum += tex2D(BrightSampler, IN.UV + float2(-1.0,  1.0) * texel).rgb;
    sum += tex2D(BrightSampler, IN.UV + float2( 1.0,  1.0) * texel).rgb;
    return float4(sum * 0.25, 1.0);
}

// 3. separable Gaussian on the quarter-size targets
float4 GaussianPS(QuadVertexOutput IN, uniform sampler2D source, uniform bool vertical) : COLOR0
{
    float2 direction = vertical ? float2(0.0, 1.0) : float2(1.0, 0.0);
    float2 tapStep = direction * TexelSize(DOWNSAMPLE_RATIO) * BlurWidth;
    float twoSigma2 = 2.0 * BlurSigma * BlurSigma;
    float3 sum = 0.0;
    float weightSum = 0.0;
    [unroll]
    for (int i = -GAUSS_RADIUS; i <= GAUSS_RADIUS; i++)
    {
        float w = exp(-(float)(i * i) / twoSigma2);
        sum += w * tex2D(source, IN.UV + tapStep * i).rgb;
        weightSum += w;
    }
    return float4(sum / weightSum, 1.0);
}

// 4. combine (full size)
float4 CombinePS(QuadVertexOutput IN, uniform bool bloomOnly) : COLOR0
{
    float3 bloom = tex2D(BlurVSampler, IN.UV).rgb;
    float3 base = tex2D(SceneSampler, IN.UV).rgb;

    bloom = adjustSaturation(bloom, BloomSaturation) * BloomIntensity;
    base = adjustSaturation(base, BaseSaturation) * BaseIntensity;
    // darken the base where the bloom is bright, so it does not burn out
    base *= (1.0 - saturate(bloom));

    float3 result = bloomOnly ? bloom : (base + bloom);
    return float4(saturate(result), 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique Bloom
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
        "Pass=BrightPass;"
        "Pass=DownSample;"
        "Pass=BlurH;"
        "Pass=BlurV;"
        "Pass=Combine;";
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

    pass BrightPass
    <
        string Script =
            "RenderColorTarget0=BrightTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 BrightPassPS();
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass DownSample
    <
        string Script =
            "RenderColorTarget0=DownTexture;"
            "RenderDepthStencilTarget=DownDepth;"
            "ClearSetColor=ClearColor;"
            "Clear=Color;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(DOWNSAMPLE_RATIO);
        PixelShader = compile ps_3_0 DownSamplePS();
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass BlurH
    <
        string Script =
            "RenderColorTarget0=BlurHTexture;"
            "RenderDepthStencilTarget=DownDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(DOWNSAMPLE_RATIO);
        PixelShader = compile ps_3_0 GaussianPS(DownSampler, false);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass BlurV
    <
        string Script =
            "RenderColorTarget0=BlurVTexture;"
            "RenderDepthStencilTarget=DownDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(DOWNSAMPLE_RATIO);
        PixelShader = compile ps_3_0 GaussianPS(BlurHSampler, true);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass Combine
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 CombinePS(false);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique BloomOnly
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
        "Pass=BrightPass;"
        "Pass=DownSample;"
        "Pass=BlurH;"
        "Pass=BlurV;"
        "Pass=Combine;";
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

    pass BrightPass
    <
        string Script =
            "RenderColorTarget0=BrightTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 BrightPassPS();
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass DownSample
    <
        string Script =
            "RenderColorTarget0=DownTexture;"
            "RenderDepthStencilTarget=DownDepth;"
            "ClearSetColor=ClearColor;"
            "Clear=Color;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(DOWNSAMPLE_RATIO);
        PixelShader = compile ps_3_0 DownSamplePS();
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass BlurH
    <
        string Script =
            "RenderColorTarget0=BlurHTexture;"
            "RenderDepthStencilTarget=DownDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(DOWNSAMPLE_RATIO);
        PixelShader = compile ps_3_0 GaussianPS(DownSampler, false);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass BlurV
    <
        string Script =
            "RenderColorTarget0=BlurVTexture;"
            "RenderDepthStencilTarget=DownDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(DOWNSAMPLE_RATIO);
        PixelShader = compile ps_3_0 GaussianPS(BlurHSampler, true);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass Combine
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 CombinePS(true);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
