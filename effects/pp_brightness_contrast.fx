/*
 * pp_brightness_contrast.fx -- Post-processing demo "E_ppBrilhoContraste"
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Radiometric Transformations" (contrast and brightness):
 *
 *   contrast:    F(x,y) = [F(x,y) - 0.5] * c + 0.5
 *   brightness:  F(x,y) = F(x,y) + b
 *   together:    F'(x,y) = (F(x,y) - 0.5) * c + 0.5 + b
 *
 * The scene (ScriptExternal) or, with UsePhoto, textures/photo.png is drawn
 * into SceneTexture, then one full-screen pass applies the transformation.
 *
 * Techniques
 *   BrightnessContrast  (c - 0.5) * Contrast + 0.5 + Brightness
 *   SplitScreen         the same on the right of SplitPosition, the original on the left
 */

#include "include/common.fxh"
#include "include/post.fxh"

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "scene";
    string ScriptOrder = "postprocess";
    string ScriptOutput = "color";
    string Script = "Technique=BrightnessContrast;";
> = 0.8;

/* ---------------------------------------------------------------------- */
/* Tweakables                                                              */
/* ---------------------------------------------------------------------- */

float Brightness
<
    string UIName = "Brightness (b)";
    string UIWidget = "slider";
    float UIMin = -1.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.1;

float Contrast
<
    string UIName = "Contrast (c)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 4.0;
    float UIStep = 0.01;
> = 1.5;

float SplitPosition
<
    string UIName = "Split Position";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.5;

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

/* ---------------------------------------------------------------------- */
/* Shaders                                                                 */
/* ---------------------------------------------------------------------- */

float3 brightnessContrast(float3 c)
{
    return (c - 0.5) * Contrast + 0.5 + Brightness;
}

float4 BrightnessContrastPS(QuadVertexOutput IN, uniform bool split) : COLOR0
{
    float3 c = tex2D(SceneSampler, IN.UV).rgb;
    float3 result = saturate(brightnessContrast(c));
    if (split)
        result = (IN.UV.x < SplitPosition) ? c : result;
    return float4(result, 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique BrightnessContrast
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
        "Pass=Adjust;";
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

    pass Adjust
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 BrightnessContrastPS(false);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique SplitScreen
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
        "Pass=Adjust;";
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

    pass Adjust
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 BrightnessContrastPS(true);
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
