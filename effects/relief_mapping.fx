/*
 * relief_mapping.fx -- Relief Mapping / Parallax Occlusion Mapping demo
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Relief Mapping/POM Mapping": a ray-tracing algorithm finds the
 * intersection of the viewing ray with the height field on the GPU.
 *
 * Ray in texture space (u, v, depth), depth = 1 - height in 0..1, entering
 * at the top (depth 0) and going away from the eye (V = normalised tangent-
 * space surface->eye vector):
 *
 *   uv(d) = uv0 + d * ds,    ds = -V.xy / V.z * DepthScale
 *
 * 1. linear search, LINEAR_STEPS (16) equal steps: advance while the ray is
 *    above the surface (d < depthMap(uv(d))); the first point at or below it
 *    ends the search, so the hit lies in (d - 1/16, d];
 * 2a. relief mapping: BINARY_STEPS (6) bisections of that interval;
 * 2b. parallax occlusion mapping: the secant between the last point above and
 *    the first point below, d = d0 + (d1 - d0) * f0 / (f0 - f1), f = d - depthMap;
 * 3. shade with the colour and normal maps at uv(d_hit); optionally a shadow
 *    ray from the hit point towards the light, linear search again.
 *
 * Textures are read with tex2Dgrad and the derivatives of the unshifted
 * coordinate, so the mip level is right even though the coordinate jumps.
 *
 * Techniques
 *   ReliefMapping          linear + binary search
 *   ReliefMappingShadowed  linear + binary search + self-shadowing
 *   ParallaxOcclusion      linear search + secant refinement
 */

#include "include/common.fxh"
#include "include/tangent_space.fxh"

#define LINEAR_STEPS  16
#define BINARY_STEPS  6
#define SHADOW_STEPS  8

#define REFINE_BINARY 0
#define REFINE_SECANT 1

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=ReliefMapping;";
> = 0.8;

float DepthScale
<
    string UIName = "Depth Scale";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 0.3;
    float UIStep = 0.005;
> = 0.08;

float ShadowDarkness
<
    string UIName = "Self-Shadow Darkness";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.6;

texture ColorTexture : DIFFUSE
<
    string ResourceName = "textures/brick_color.png";
    string ResourceType = "2D";
    string UIName = "Color Texture";
>;

texture NormalTexture : NORMAL
<
    string ResourceName = "textures/brick_normal.png";
    string ResourceType = "2D";
    string UIName = "Normal Map";
>;

texture HeightTexture : HEIGHT
<
    string ResourceName = "textures/brick_height.png";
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

// depth = 1 - height
float depthMap(float2 uv, float2 dx, float2 dy)
{
    return 1.0 - tex2Dgrad(HeightSampler, uv, dx, dy).r;
}

// Returns the depth of the first intersection of uv0 + d * ds with the height field.
float intersectHeightField(float2 uv0, float2 ds, float2 dx, float2 dy, int refinement)
{
    const float size = 1.0 / LINEAR_STEPS;

    // 1. linear search
    float depth = 0.0;
    [unroll]
    for (int i = 0; i < LINEAR_STEPS; i++)
    {
        float t = depthMap(uv0 + ds * depth, dx, dy);
        depth += (depth < t) ? size : 0.0;
    }

    float lo = max(depth - size, 0.0);   // above the surface (or the entry point)
    float hi = depth;                      // at or below the surface

    if (refinement == REFINE_BINARY)
    {
        // 2a. binary search
        [unroll]
        for (int j = 0; j < BINARY_STEPS; j++)
        {
            float mid = 0.5 * (lo + hi);
            float t = depthMap(uv0 + ds * mid, dx, dy);
            bool below = (mid >= t);
            hi = below ? mid : hi;
            lo = below ? lo : mid;
        }
        return hi;
    }
    else
    {
        // 2b. secant between the last sample above and the first below
        float f0 = lo - depthMap(uv0 + ds * lo, dx, dy);   // < 0 (above)
        float f1 = hi - depthMap(uv0 + ds * hi, dx, dy);   // >= 0 (below)
        float denom = f1 - f0;
        float w = (denom > 1.0e-5) ? (-f0 / denom) : 1.0;
        return lerp(lo, hi, saturate(w));
    }
}

// 1 if the point (uv, depth) sees the light, else 1 - ShadowDarkness.
float selfShadow(float2 uv, float depth, float3 l, float2 dx, float2 dy)
{
    // towards the light the ray rises: uv moves by +l.xy / l.z per unit of depth
    float2 dsLight = l.xy / max(l.z, 0.05) * DepthScale;
    float occluded = 0.0;
    [unroll]
    for (int i = 1; i <= SHADOW_STEPS; i++)
    {
        float d = depth * (1.0 - (float)i / SHADOW_STEPS);
        float2 uvs = uv + dsLight * (depth - d);
        float t = depthMap(uvs, dx, dy);
        occluded = max(occluded, (t < d - 0.01) ? 1.0 : 0.0);
    }
    // light below the horizon: fully in shadow
    occluded = (l.z > 0.0) ? occluded : 1.0;
    return 1.0 - ShadowDarkness * occluded;
}

float4 ReliefPS(TangentSpaceVertex IN, uniform int refinement, uniform bool shadows) : COLOR0
{
    float3 v = normalize(IN.EyeVec);
    float3 l = normalize(IN.LightVec);

    float2 dx = ddx(IN.UV);
    float2 dy = ddy(IN.UV);

    float2 ds = -v.xy / max(v.z, 0.05) * DepthScale;
    float depth = intersectHeightField(IN.UV, ds, dx, dy, refinement);
    float2 uv = IN.UV + ds * depth;

    float3 color = tex2Dgrad(ColorSampler, uv, dx, dy).rgb;
    float3 n = unpackNormal(tex2Dgrad(NormalSampler, uv, dx, dy), 1.0);

    float3 diffuse, specular;
    phongLighting(n, l, v, LightColor, color, SpecularColor, Shininess, diffuse, specular);
    float shadow = 1.0;
    if (shadows)
        shadow = selfShadow(uv, depth, l, dx, dy);

    return float4(AmbientColor * color + shadow * (diffuse + specular), 1.0);
}

technique ReliefMapping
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
        PixelShader = compile ps_3_0 ReliefPS(REFINE_BINARY, false);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique ReliefMappingShadowed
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
        PixelShader = compile ps_3_0 ReliefPS(REFINE_BINARY, true);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique ParallaxOcclusion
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
        PixelShader = compile ps_3_0 ReliefPS(REFINE_SECANT, false);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
