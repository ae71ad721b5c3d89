/*
 * cone_step_mapping.fx -- Cone Step Mapping demo (Dummer 2006)
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Simulation of Detailed Surfaces" (Cone Step Mapping).
 *
 * The cone map stores, per texel, the height (red, 1 = top, depth = 1 - height)
 * and the cone ratio c (green) = tan of the half-angle of the widest upward
 * cone with its apex on the height field that contains no height-field point:
 * horizontal extent (texture units) per unit of depth (0..1). Values above 1
 * are stored as 1 (still conservative).
 *
 * Ray in texture space (u, v, depth), V = normalised tangent-space
 * surface->eye vector:
 *
 *   dir      = (ds, 1)  per unit of depth,  ds = -V.xy / V.z * DepthScale
 *   rayRatio = length(ds)
 *   repeat:  h  = depthMap(p.xy) - p.z          (height of the ray above the surface)
 *            dt = c * h / (c + rayRatio)         (distance to the cone's boundary)
 *            p += dir * dt
 *
 * Every step goes exactly to the boundary of the empty cone, so the ray never
 * passes through the surface and converges on the first intersection.
 * Loop with dynamic flow, so texels are read with tex2Dlod (mip 0).
 *
 * Techniques
 *   ConeStepMapping      32 cone steps
 *   ConeStepMappingFast  10 cone steps
 */

#include "include/common.fxh"
#include "include/tangent_space.fxh"

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=ConeStepMapping;";
> = 0.8;

float DepthScale
<
    string UIName = "Depth Scale";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 0.3;
    float UIStep = 0.005;
> = 0.08;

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

texture ConeTexture
<
    string ResourceName = "textures/brick_cone.png";
    string ResourceType = "2D";
    string UIName = "Cone Map (R height, G cone ratio)";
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

// cone ratios do not average well: no mip-maps
sampler2D ConeSampler = sampler_state
{
    Texture = <ConeTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = None;
    AddressU = Wrap;
    AddressV = Wrap;
};

// Returns the texture coordinate where the ray uv0 + d * ds meets the height field.
float2 coneStep(float2 uv0, float2 ds, int steps)
{
    float3 p = float3(uv0, 0.0);
    float3 dir = float3(ds, 1.0);
    float rayRatio = length(ds);

    [loop]
    for (int i = 0; i < steps; i++)
    {
        float4 cone = tex2Dlod(ConeSampler, float4(p.xy, 0.0, 0.0));
        float depth = 1.0 - cone.r;
        float coneRatio = cone.g;
        float h = max(depth - p.z, 0.0);
        p += dir * (coneRatio * h / (coneRatio + rayRatio + 1.0e-5));
    }
    return p.xy;
}

float4 ConeStepPS(TangentSpaceVertex IN, uniform int steps) : COLOR0
{
    float3 v = normalize(IN.EyeVec);
    float3 l = normalize(IN.LightVec);

    // mip level from the unshifted coordinate (derivatives taken outside the loop)
    float2 dx = ddx(IN.UV);
    float2 dy = ddy(IN.UV);

    float2 ds = -v.xy / max(v.z, 0.05) * DepthScale;
    float2 uv = coneStep(IN.UV, ds, steps);
    float3 color = tex2Dgrad(ColorSampler, uv, dx, dy).rgb;
    float3 n = unpackNormal(tex2Dgrad(NormalSampler, uv, dx, dy), 1.0);
    return float4(phongShading(n, l, v, color), 1.0);
}

technique ConeStepMapping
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
        PixelShader = compile ps_3_0 ConeStepPS(32);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique ConeStepMappingFast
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
        PixelShader = compile ps_3_0 ConeStepPS(10);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
