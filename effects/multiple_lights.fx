/*
 * multiple_lights.fx -- Multiple Lights with Attenuation demo
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Attenuation" (the XNA "Multiple Lights" demo, techniques 0 and 1).
 *
 *   I_total = Ka + sum over lights  att_i * (Kd Ld (N.L_i) + Ks Is (R_i.V)^shininess)
 *
 * Quadratic range attenuation (the lecture's formula):
 *   att = Max((L_range - distance) / L_range, 0)^2
 *       = pow(saturate((lightRadius - lightDistance) / lightRadius), 2)
 * Classic polynomial attenuation (for comparison):
 *   att = 1 / (a + b d + c d^2)
 * Spot light cone: smoothstep(cos(outer), cos(inner), dot(-L, spotDirection)),
 * multiplied with the range attenuation.
 *
 * Techniques
 *   OneLight                   point light 0, no attenuation
 *   ThreePointLights           point lights 0..2, quadratic range attenuation
 *   ThreePointLightsSpot       the three point lights plus spot light 0
 *   ThreePointLightsPolynomial point lights 0..2 with 1 / (a + b d + c d^2)
 */

#include "include/common.fxh"

#define MAX_POINT_LIGHTS 3

// attenuation modes (compile arguments of MultiLightPS)
#define ATTEN_NONE       0
#define ATTEN_RANGE      1
#define ATTEN_POLYNOMIAL 2

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=ThreePointLightsSpot;";
> = 0.8;

/* ---------------------------------------------------------------------- */
/* Lights                                                                  */
/* ---------------------------------------------------------------------- */

float3 Light0Position : POSITION
<
    string Object = "PointLight0";
    string Space = "World";
    string UIName = "Point Light 0 Position";
> = {-1.5, 1.5, 1.5};

float3 Light0Color : COLOR
<
    string Object = "PointLight0";
    string UIName = "Point Light 0 Color";
    string UIWidget = "Color";
> = {1.0, 0.9, 0.8};

float Light0Range
<
    string UIName = "Point Light 0 Range";
    string UIWidget = "slider";
    float UIMin = 0.1;
    float UIMax = 20.0;
    float UIStep = 0.1;
> = 5.0;

float3 Light1Position : POSITION
<
    string Object = "PointLight1";
    string Space = "World";
    string UIName = "Point Light 1 Position";
> = {2.0, 0.5, 1.0};

float3 Light1Color : COLOR
<
    string Object = "PointLight1";
    string UIName = "Point Light 1 Color";
    string UIWidget = "Color";
> = {0.3, 0.5, 1.0};

float Light1Range
<
    string UIName = "Point Light 1 Range";
    string UIWidget = "slider";
    float UIMin = 0.1;
    float UIMax = 20.0;
    float UIStep = 0.1;
> = 4.0;

float3 Light2Position : POSITION
<
    string Object = "PointLight2";
    string Space = "World";
    string UIName = "Point Light 2 Position";
> = {0.0, -2.0, 1.5};

float3 Light2Color : COLOR
<
    string Object = "PointLight2";
    string UIName = "Point Light 2 Color";
    string UIWidget = "Color";
> = {0.4, 1.0, 0.4};

float Light2Range
<
    string UIName = "Point Light 2 Range";
    string UIWidget = "slider";
    float UIMin = 0.1;
    float UIMax = 20.0;
    float UIStep = 0.1;
> = 4.0;

float3 SpotPosition : POSITION
<
    string Object = "SpotLight0";
    string Space = "World";
    string UIName = "Spot Light Position";
> = {0.0, 3.0, 0.5};

float3 SpotDirection : DIRECTION
<
    string Object = "SpotLight0";
    string Space = "World";
    string UIName = "Spot Light Direction";
> = {0.0, -1.0, 0.0};

float3 SpotColor : COLOR
<
    string Object = "SpotLight0";
    string UIName = "Spot Light Color";
    string UIWidget = "Color";
> = {1.0, 1.0, 0.8};

float SpotRange
<
    string UIName = "Spot Light Range";
    string UIWidget = "slider";
    float UIMin = 0.1;
    float UIMax = 20.0;
    float UIStep = 0.1;
> = 6.0;

float SpotInnerAngle
<
    string UIName = "Spot Inner Half-Angle (deg)";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 89.0;
    float UIStep = 0.5;
> = 15.0;

float SpotOuterAngle
<
    string UIName = "Spot Outer Half-Angle (deg)";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 89.0;
    float UIStep = 0.5;
> = 25.0;

float3 AttenuationCoefficients
<
    string UIName = "Attenuation a, b, c (1/(a+bd+cd^2))";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 2.0;
    float UIStep = 0.01;
> = {1.0, 0.2, 0.1};

/* ---------------------------------------------------------------------- */
/* Material                                                                */
/* ---------------------------------------------------------------------- */

float3 AmbientColor : AMBIENT
<
    string UIName = "Ambient (Ka)";
    string UIWidget = "Color";
> = {0.05, 0.05, 0.05};

float3 DiffuseColor : DIFFUSE
<
    string UIName = "Diffuse (Kd)";
    string UIWidget = "Color";
> = {0.8, 0.8, 0.8};

float3 SpecularColor : SPECULAR
<
    string UIName = "Specular (Ks)";
    string UIWidget = "Color";
> = {0.6, 0.6, 0.6};

float Shininess : SPECULARPOWER
<
    string UIName = "Shininess";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 256.0;
    float UIStep = 1.0;
> = 48.0;

/* ---------------------------------------------------------------------- */
/* Shaders                                                                 */
/* ---------------------------------------------------------------------- */

struct LitVertex
{
    float4 HPosition   : POSITION;
    float3 WorldPos    : TEXCOORD0;
    float3 WorldNormal : TEXCOORD1;
};

LitVertex MultiLightVS(AppVertex IN)
{
    LitVertex OUT;
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.WorldPos = WorldPosition(IN.Position);
    OUT.WorldNormal = WorldNormal(IN.Normal);
    return OUT;
}

float attenuate(float d, float range, int mode)
{
    if (mode == ATTEN_RANGE)
        return rangeAttenuation(d, range);
    if (mode == ATTEN_POLYNOMIAL)
        return polynomialAttenuation(d, AttenuationCoefficients);
    return 1.0;
}

// Adds one light's attenuated diffuse + specular to the running sums.
void addLight(float3 P, float3 N, float3 V, float3 lightPos, float3 lightColor,
              float attenuation, inout float3 diffuseSum, inout float3 specularSum)
{
    float3 L = normalize(lightPos - P);
    float3 diffuse, specular;
    phongLighting(N, L, V, lightColor, DiffuseColor, SpecularColor, Shininess,
                  diffuse, specular);
    diffuseSum += attenuation * diffuse;
    specularSum += attenuation * specular;
}

float4 MultiLightPS(LitVertex IN,
                    uniform int numPointLights,
                    uniform int attenuationMode,
                    uniform bool useSpot) : COLOR0
{
    float3 lightPos[MAX_POINT_LIGHTS] = { Light0Position, Light1Position, Light2Position };
    float3 lightColor[MAX_POINT_LIGHTS] = { Light0Color, Light1Color, Light2Color };
    float lightRange[MAX_POINT_LIGHTS] = { Light0Range, Light1Range, Light2Range };

    float3 P = IN.WorldPos;
    float3 N = normalize(IN.WorldNormal);
    float3 V = normalize(EyePosition() - P);

    float3 diffuseSum = 0.0;
    float3 specularSum = 0.0;

    [unroll]
    for (int i = 0; i < numPointLights; i++)
    {
        float lightDistance = length(lightPos[i] - P);
        float attenuation = attenuate(lightDistance, lightRange[i], attenuationMode);
        addLight(P, N, V, lightPos[i], lightColor[i], attenuation, diffuseSum, specularSum);
    }

    if (useSpot)
    {
        float3 toLight = SpotPosition - P;
        float spotDistance = length(toLight);
        float cosAngle = dot(-toLight / spotDistance, normalize(SpotDirection));
        float cone = smoothstep(cos(radians(SpotOuterAngle)), cos(radians(SpotInnerAngle)), cosAngle);
        float attenuation = cone * rangeAttenuation(spotDistance, SpotRange);
        addLight(P, N, V, SpotPosition, SpotColor, attenuation, diffuseSum, specularSum);
    }

    return float4(AmbientColor + diffuseSum + specularSum, 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique OneLight
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 MultiLightVS();
        PixelShader = compile ps_3_0 MultiLightPS(1, ATTEN_NONE, false);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique ThreePointLights
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 MultiLightVS();
        PixelShader = compile ps_3_0 MultiLightPS(3, ATTEN_RANGE, false);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique ThreePointLightsSpot
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 MultiLightVS();
        PixelShader = compile ps_3_0 MultiLightPS(3, ATTEN_RANGE, true);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique ThreePointLightsPolynomial
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 MultiLightVS();
        PixelShader = compile ps_3_0 MultiLightPS(3, ATTEN_POLYNOMIAL, false);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
