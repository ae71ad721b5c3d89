/*
 * pp_radial_blur.fx -- Post-processing demo: radial motion blur (image composition)
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Post-Processing" (digital image processing: image composition --
 * radial motion blur).
 *
 * Each pixel averages N samples taken on the line towards the blur centre C,
 * i.e. copies of the image scaled about C by factors from 1 - BlurStart down
 * to 1 - BlurStart - BlurWidth:
 *
 *   s_i    = 1 - BlurStart - BlurWidth * i / (N - 1),      i = 0 .. N-1
 *   blur   = (1/N) sum_i F(C + (uv - C) * s_i)
 *
 * The composite technique renders the blurred image into a target and then
 * composes it with the sharp image:  out = SceneWeight * F + BlurWeight * blur.
 *
 * Techniques
 *   RadialBlur           one pass, 16 samples
 *   RadialBlurComposite  blur into BlurTexture, then compose with the original
 */

#include "include/common.fxh"
#include "include/post.fxh"

#define RADIAL_SAMPLES 16

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=RadialBlur;";
> = 0.8;

float2 BlurCenter
<
    string UIName = "Blur Center (u, v)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = {0.5, 0.5};

float BlurStart
<
    string UIName = "Blur Start";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.0;

float BlurWidth
<
    string UIName = "Blur Width";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.15;

float SceneWeight
<
    string UIName = "Sharp Image Weight";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 2.0;
    float UIStep = 0.01;
> = 0.5;

float BlurWeight
<
    string UIName = "Blurred Image Weight";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 2.0;
    float UIStep = 0.01;
> = 0.7;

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

float3 radialBlur(float2 uv)
{
    float2 d = uv - BlurCenter;
    float3 sum = 0.0;
    [unroll]
    for (int i = 0; i < RADIAL_SAMPLES; i++)
    {
        float scale = 1.0 - BlurStart - BlurWidth * ((float)i / (RADIAL_SAMPLES - 1));
        sum += tex2D(SceneSampler, BlurCenter + d * scale).rgb;
    }
    return sum / RADIAL_SAMPLES;
}

float4 RadialBlurPS(QuadVertexOutput IN) : COLOR0
{
    return float4(radialBlur(IN.UV), 1.0);
}

float4 ComposePS(QuadVertexOutput IN) : COLOR0
{
    float3 sharp = tex2D(SceneSampler, IN.UV).rgb;
    float3 blurred = tex2D(BlurSampler, IN.UV).rgb;
    return float4(saturate(SceneWeight * sharp + BlurWeight * blurred), 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique RadialBlur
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
        PixelShader = compile ps_3_0 RadialBlurPS();
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique RadialBlurComposite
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
        "Pass=Blur;"
        "Pass=Compose;";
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
            "RenderColorTarget0=BlurTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 RadialBlurPS();
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass Compose
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 ComposePS();
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
