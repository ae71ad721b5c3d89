/*
 * cube_map_reflection.fx -- Environment Reflection / Refraction demo (cube mapping)
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Reflection/Refraction" (PS_CubeMapReflect, FX Composer demo).
 *
 *   e = normalize(eye - P)  (surface -> eye),  n = normalize(N)
 *   reflectCoord = reflect(-e, n)
 *   refractCoord = refract(-e, n, eta)        eta = n1 / n2 (0.87 in the lecture)
 *   final = 0.9 * texCUBE(reflectCoord) + 0.1 * texCUBE(refractCoord)
 *   Fresnel (Schlick): F = F0 + (1 - F0) (1 - n.e)^5,
 *   final = lerp(refraction, reflection, F)
 *
 * The cube map is looked up with world-space vectors.
 *
 * Techniques
 *   Reflection         texCUBE(reflect(-e, n))
 *   Refraction         texCUBE(refract(-e, n, eta))
 *   ReflectRefractMix  90% reflection + 10% refraction (ReflectionAmount)
 *   FresnelMix         reflection and refraction weighted by Schlick's Fresnel term
 */

#include "include/common.fxh"

#define MODE_REFLECT 0
#define MODE_REFRACT 1
#define MODE_MIX     2
#define MODE_FRESNEL 3

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=FresnelMix;";
> = 0.8;

/* ---------------------------------------------------------------------- */
/* Tweakables                                                              */
/* ---------------------------------------------------------------------- */

float RefractionRatio
<
    string UIName = "Refraction Index Ratio (n1/n2)";
    string UIWidget = "slider";
    float UIMin = 0.5;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.87;

float ReflectionAmount
<
    string UIName = "Reflection Amount (mix)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.9;

float FresnelF0
<
    string UIName = "Fresnel F0 (reflectance at normal incidence)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.1;

float FresnelPower
<
    string UIName = "Fresnel Power";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 10.0;
    float UIStep = 0.1;
> = 5.0;

float3 RefractionTint
<
    string UIName = "Refraction Tint";
    string UIWidget = "Color";
> = {0.9, 1.0, 0.95};

texture EnvironmentMap : ENVIRONMENT
<
    string ResourceName = "textures/envmap.dds";
    string ResourceType = "Cube";
    string UIName = "Environment Cube Map";
>;

samplerCUBE EnvironmentSampler = sampler_state
{
    Texture = <EnvironmentMap>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Clamp;
    AddressV = Clamp;
    AddressW = Clamp;
};

/* ---------------------------------------------------------------------- */
/* Shaders                                                                 */
/* ---------------------------------------------------------------------- */

struct EnvVertex
{
    float4 HPosition : POSITION;
    float3 Normal    : TEXCOORD0;   // world space
    float3 EyeVec    : TEXCOORD1;   // surface -> eye, world space
};

EnvVertex EnvVS(AppVertex IN)
{
    EnvVertex OUT;
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.Normal = WorldNormal(IN.Normal);
    OUT.EyeVec = EyePosition() - WorldPosition(IN.Position);
    return OUT;
}

float4 PS_CubeMap(EnvVertex IN, uniform int mode) : COLOR0
{
    float3 n = normalize(IN.Normal);
    float3 e = normalize(IN.EyeVec);

    // Reflection
    float3 reflectCoord = reflect(-e, n);
    float3 reflectColor = texCUBE(EnvironmentSampler, reflectCoord).rgb;
    // Refraction
    float3 refractCoord = refract(-e, n, RefractionRatio);
    float3 refractColor = texCUBE(EnvironmentSampler, refractCoord).rgb * RefractionTint;

    float3 result;
    if (mode == MODE_REFLECT)
        result = reflectColor;
    else if (mode == MODE_REFRACT)
        result = refractColor;
    else if (mode == MODE_MIX)
        result = reflectColor * ReflectionAmount + (1.0 - ReflectionAmount) * refractColor;
    else
    {
        float fresnel = schlickFresnel(dot(n, e), FresnelF0, FresnelPower);
        result = lerp(refractColor, reflectColor, fresnel);
    }
    return float4(result, 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique Reflection
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 EnvVS();
        PixelShader = compile ps_3_0 PS_CubeMap(MODE_REFLECT);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique Refraction
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 EnvVS();
        PixelShader = compile ps_3_0 PS_CubeMap(MODE_REFRACT);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique ReflectRefractMix
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 EnvVS();
        PixelShader = compile ps_3_0 PS_CubeMap(MODE_MIX);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique FresnelMix
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 EnvVS();
        PixelShader = compile ps_3_0 PS_CubeMap(MODE_FRESNEL);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
