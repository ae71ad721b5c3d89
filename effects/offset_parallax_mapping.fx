/*
 * offset_parallax_mapping.fx -- Offset Parallax Mapping demo (parallax with offset limiting)
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Offset Parallax Mapping" (after Welsh 04, "Parallax mapping with
 * offset limiting"): a heuristic for the parallax effect that improves normal
 * mapping. The texture coordinate is shifted towards the viewer by the height:
 *
 *   h   = height(uv) * scale + bias          (lecture: tex.w * parallaxScale - parallaxBias)
 *   uv' = uv + h * V.xy                       V = normalize(eyeVec), tangent space
 *
 * Offset limiting: V.xy is NOT divided by V.z, so the offset never exceeds
 * h and the image does not swim at grazing angles. The classic (unlimited)
 * form uv + h * V.xy / V.z is the second technique, for comparison.
 * The colour and normal maps are then read at uv' and lit per pixel (Phong).
 *
 * Techniques
 *   ParallaxOffsetLimiting  uv + h * V.xy
 *   ParallaxClassic         uv + h * V.xy / V.z
 *   NormalMappingOnly       no offset (reference)
 */

#include "include/common.fxh"
#include "include/tangent_space.fxh"

#define PARALLAX_NONE     0
#define PARALLAX_LIMITED  1
#define PARALLAX_CLASSIC  2

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=ParallaxOffsetLimiting;";
> = 0.8;

float ParallaxScale
<
    string UIName = "Parallax Scale";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 0.1;
    float UIStep = 0.001;
> = 0.04;

float ParallaxBias
<
    string UIName = "Parallax Bias";
    string UIWidget = "slider";
    float UIMin = -0.1;
    float UIMax = 0.1;
    float UIStep = 0.001;
> = -0.02;

float Bumpiness
<
    string UIName = "Bumpiness";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 3.0;
    float UIStep = 0.05;
> = 1.0;

texture ColorTexture : DIFFUSE
<
    string ResourceName = "textures/rock_color.png";
    string ResourceType = "2D";
    string UIName = "Color Texture";
>;

texture NormalTexture : NORMAL
<
    string ResourceName = "textures/rock_normal.png";
    string ResourceType = "2D";
    string UIName = "Normal Map";
>;

texture HeightTexture : HEIGHT
<
    string ResourceName = "textures/rock_height.png";
    string ResourceType = "2D";
    string UIName = "Height Map";
>;

sampler2D ColorSampler = sampler_state
{
    Texture = <ColorTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

sampler2D NormalSampler = sampler_state
{
    Texture = <NormalTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

sampler2D HeightSampler = sampler_state
{
    Texture = <HeightTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

float2 parallaxOffset(float2 uv, float3 v, int mode)
{
    float h = tex2D(HeightSampler, uv).r * ParallaxScale + ParallaxBias;
    if (mode == PARALLAX_LIMITED)
        return uv + h * v.xy;
    if (mode == PARALLAX_CLASSIC)
        return uv + h * v.xy / max(v.z, 0.05);
    return uv;
}

float4 ParallaxPS(TangentSpaceVertex IN, uniform int mode) : COLOR0
{
    float3 v = normalize(IN.EyeVec);
    float3 l = normalize(IN.LightVec);

    float2 uv = parallaxOffset(IN.UV, v, mode);

    float3 color = tex2D(ColorSampler, uv).rgb;
    float3 n = unpackNormal(tex2D(NormalSampler, uv), Bumpiness);
    return float4(phongShading(n, l, v, color), 1.0);
}

technique ParallaxOffsetLimiting
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 TangentSpaceVS();
        PixelShader = compile ps_3_0 ParallaxPS(PARALLAX_LIMITED);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique ParallaxClassic
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 TangentSpaceVS();
        PixelShader = compile ps_3_0 ParallaxPS(PARALLAX_CLASSIC);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique NormalMappingOnly
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 TangentSpaceVS();
        PixelShader = compile ps_3_0 ParallaxPS(PARALLAX_NONE);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
