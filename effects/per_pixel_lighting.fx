/*
 * per_pixel_lighting.fx -- Per-Pixel Illumination demo
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Per-Pixel Illumination" (the XNA demo, techniques 0 and 1).
 *
 *   I_total    = I_ambient + sum over lights (I_diffuse + I_specular)
 *   I_ambient  = Ka
 *   I_diffuse  = Kd * Ld * (N.L)
 *   I_specular = Ks * Is * (R.V)^shininess,   R = reflect(-L, N)        (Phong)
 *   I_specular = Ks * Is * (N.H)^shininess,   H = normalize(L + V)      (Blinn-Phong)
 *
 * Techniques
 *   PerVertexPhong      the model evaluated in the vertex shader (Gouraud interpolation)
 *   PerPixelPhong       the same model evaluated per pixel
 *   PerPixelBlinnPhong  per pixel with the half vector H instead of R
 */

#include "include/common.fxh"

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=PerPixelPhong;";
> = 0.8;

/* ---------------------------------------------------------------------- */
/* Tweakables                                                              */
/* ---------------------------------------------------------------------- */

float3 LightPosition : POSITION
<
    string Object = "PointLight0";
    string Space = "World";
    string UIName = "Light Position";
> = {-0.5, 2.0, 1.25};

float3 LightColor : COLOR
<
    string Object = "PointLight0";
    string UIName = "Light Color";
    string UIWidget = "Color";
> = {1.0, 1.0, 1.0};

float3 AmbientColor : AMBIENT
<
    string UIName = "Ambient (Ka)";
    string UIWidget = "Color";
> = {0.08, 0.08, 0.10};

float3 DiffuseColor : DIFFUSE
<
    string UIName = "Diffuse (Kd)";
    string UIWidget = "Color";
> = {0.75, 0.30, 0.20};

float3 SpecularColor : SPECULAR
<
    string UIName = "Specular (Ks)";
    string UIWidget = "Color";
> = {1.0, 1.0, 1.0};

float Shininess : SPECULARPOWER
<
    string UIName = "Shininess";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 256.0;
    float UIStep = 1.0;
> = 32.0;

/* ---------------------------------------------------------------------- */
/* Per-vertex Phong                                                        */
/* ---------------------------------------------------------------------- */

struct VertexLitOutput
{
    float4 HPosition : POSITION;
    float4 Color     : COLOR0;
};

VertexLitOutput PerVertexVS(AppVertex IN)
{
    VertexLitOutput OUT;
    float3 worldPos = WorldPosition(IN.Position);
    float3 N = WorldNormal(IN.Normal);
    float3 L = normalize(LightPosition - worldPos);
    float3 V = normalize(EyePosition() - worldPos);

    float3 diffuse, specular;
    phongLighting(N, L, V, LightColor, DiffuseColor, SpecularColor, Shininess,
                  diffuse, specular);

    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.Color = float4(AmbientColor + diffuse + specular, 1.0);
    return OUT;
}

float4 PerVertexPS(VertexLitOutput IN) : COLOR0
{
    return IN.Color;
}

/* ---------------------------------------------------------------------- */
/* Per-pixel Phong and Blinn-Phong                                         */
/* ---------------------------------------------------------------------- */

struct PixelLitVertex
{
    float4 HPosition   : POSITION;
    float3 WorldNormal : TEXCOORD0;
    float3 LightVec    : TEXCOORD1;   // surface -> light, world space
    float3 EyeVec      : TEXCOORD2;   // surface -> eye, world space
};

PixelLitVertex PerPixelVS(AppVertex IN)
{
    PixelLitVertex OUT;
    float3 worldPos = WorldPosition(IN.Position);
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.WorldNormal = WorldNormal(IN.Normal);
    OUT.LightVec = LightPosition - worldPos;
    OUT.EyeVec = EyePosition() - worldPos;
    return OUT;
}

// useBlinn is bound by the compile statement of each technique.
float4 PerPixelPS(PixelLitVertex IN, uniform bool useBlinn) : COLOR0
{
    float3 N = normalize(IN.WorldNormal);
    float3 L = normalize(IN.LightVec);
    float3 V = normalize(IN.EyeVec);

    float3 diffuse, specular;
    if (useBlinn)
        blinnPhongLighting(N, L, V, LightColor, DiffuseColor, SpecularColor, Shininess,
                           diffuse, specular);
    else
        phongLighting(N, L, V, LightColor, DiffuseColor, SpecularColor, Shininess,
                      diffuse, specular);

    return float4(AmbientColor + diffuse + specular, 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique PerVertexPhong
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 PerVertexVS();
        PixelShader = compile ps_3_0 PerVertexPS();
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique PerPixelPhong
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 PerPixelVS();
        PixelShader = compile ps_3_0 PerPixelPS(false);
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique PerPixelBlinnPhong
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 PerPixelVS();
        PixelShader = compile ps_3_0 PerPixelPS(true);
        ZEnable = true;
        ZWriteEnable = true;
        ZFunc = LessEqual;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
