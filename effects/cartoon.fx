/*
 * cartoon.fx -- Cartoon Rendering demo (toon shading + edge outline)
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Cartoon Rendering": render the scene like a hand-drawn cartoon, with
 * a fixed and small number of tones and an edge outline. The result of the
 * lighting model is mapped to the tones; for two tones:
 *
 *   IF Phong(x, y, z) < 0.5  Intensity = 0.7  ELSE  Intensity = 1
 *
 * In general, with n tones and the diffuse term I = N.L:
 *   level     = min(floor(I * n), n - 1)                  (0 .. n-1)
 *   intensity = lerp(ShadowTone, 1, level / (n - 1))
 * (n = 2, ShadowTone = 0.7 is exactly the rule above), plus a one-tone
 * highlight where (R.V)^shininess >= SpecularThreshold.
 *
 * Edge outline, two ways:
 *  - TonesOutline (post-processing): the toon colour and the normal + depth
 *    of each pixel go to two render targets; a full-screen pass runs the
 *    Sobel operator Gx = [-1 0 1; -2 0 2; -1 0 1], Gy = Gx^T on the normals
 *    and on the depth and draws OutlineColor where |G| is large.
 *  - TonesSilhouette (geometry): the back faces, pushed out along the normal
 *    by OutlineWidth, drawn in OutlineColor behind the toon-shaded front faces.
 *
 * Techniques
 *   TwoTones         2 tones (the lecture's rule)
 *   ThreeTones       3 tones
 *   TonesOutline     3 tones + Sobel edges of normals and depth (render targets)
 *   TonesSilhouette  3 tones + back-face extrusion outline
 */

#include "include/common.fxh"
#include "include/post.fxh"

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "sceneorobject";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=TonesOutline;";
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

float3 BaseColor : DIFFUSE
<
    string UIName = "Base Color";
    string UIWidget = "Color";
> = {0.95, 0.45, 0.15};

float3 HighlightColor : SPECULAR
<
    string UIName = "Highlight Color";
    string UIWidget = "Color";
> = {1.0, 1.0, 0.9};

float Shininess : SPECULARPOWER
<
    string UIName = "Shininess";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 256.0;
    float UIStep = 1.0;
> = 32.0;

float SpecularThreshold
<
    string UIName = "Highlight Threshold";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.5;

float TwoToneShadow
<
    string UIName = "2 Tones: Shadow Intensity";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.7;

float ThreeToneShadow
<
    string UIName = "3 Tones: Darkest Intensity";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.4;

float3 OutlineColor
<
    string UIName = "Outline Color";
    string UIWidget = "Color";
> = {0.0, 0.0, 0.0};

float OutlineWidth
<
    string UIName = "Silhouette Width (object units)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 0.1;
    float UIStep = 0.001;
> = 0.02;

float NormalSensitivity
<
    string UIName = "Edge Sensitivity to Normals";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 4.0;
    float UIStep = 0.01;
> = 1.0;

float DepthSensitivity
<
    string UIName = "Edge Sensitivity to Depth";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 100.0;
    float UIStep = 0.5;
> = 20.0;

float EdgeThreshold
<
    string UIName = "Edge Threshold";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 2.0;
    float UIStep = 0.01;
> = 0.4;

float DepthRange
<
    string UIName = "Depth Range (eye distance mapped to 1)";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 100.0;
    float UIStep = 0.5;
> = 20.0;

float4 BackgroundColor
<
    string UIName = "Background (TonesOutline)";
    string UIWidget = "Color";
> = {0.85, 0.88, 0.92, 1.0};

float4 NormalDepthClear
<
    string UIName = "Normal/Depth Clear Value";
    string UIWidget = "None";
> = {0.5, 0.5, 0.5, 1.0};

/* ---------------------------------------------------------------------- */
/* Render targets (TonesOutline)                                           */
/* ---------------------------------------------------------------------- */

texture ColorTexture : RENDERCOLORTARGET
<
    float2 ViewportRatio = {1.0, 1.0};
    int MipLevels = 1;
    string Format = "A8R8G8B8";
    string UIWidget = "None";
>;

sampler2D ColorSampler = sampler_state
{
    Texture = <ColorTexture>;
    MinFilter = Point;
    MagFilter = Point;
    MipFilter = None;
    AddressU = Clamp;
    AddressV = Clamp;
};

texture NormalDepthTexture : RENDERCOLORTARGET
<
    float2 ViewportRatio = {1.0, 1.0};
    int MipLevels = 1;
    string Format = "A16B16G16R16F";
    string UIWidget = "None";
>;

sampler2D NormalDepthSampler = sampler_state
{
    Texture = <NormalDepthTexture>;
    MinFilter = Point;
    MagFilter = Point;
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
/* Toon shading                                                            */
/* ---------------------------------------------------------------------- */

struct ToonVertex
{
    float4 HPosition   : POSITION;
    float3 WorldNormal : TEXCOORD0;
    float3 LightVec    : TEXCOORD1;
    float3 EyeVec      : TEXCOORD2;
};

ToonVertex ToonVS(AppVertex IN)
{
    ToonVertex OUT;
    float3 worldPos = WorldPosition(IN.Position);
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.WorldNormal = WorldNormal(IN.Normal);
    OUT.LightVec = LightPosition - worldPos;
    OUT.EyeVec = EyePosition() - worldPos;
    return OUT;
}

// n tones between shadowTone and 1.
float quantize(float intensity, int tones, float shadowTone)
{
    float level = min(floor(saturate(intensity) * tones), tones - 1.0);
    return lerp(shadowTone, 1.0, level / (tones - 1.0));
}

float4 ToonPS(ToonVertex IN, uniform int tones, uniform float shadowTone) : COLOR0
{
    float3 N = normalize(IN.WorldNormal);
    float3 L = normalize(IN.LightVec);
    float3 V = normalize(IN.EyeVec);

    float diffuse = dot(N, L);
    float intensity = quantize(diffuse, tones, shadowTone);

    float3 R = reflect(-L, N);
    float specular = pow(saturate(dot(R, V)), Shininess) * step(0.0, diffuse);
    float highlight = step(SpecularThreshold, specular);

    float3 color = BaseColor * LightColor * intensity;
    color = lerp(color, HighlightColor, highlight);
    return float4(color, 1.0);
}

/* ---------------------------------------------------------------------- */
/* Normal + depth pass and Sobel outline (TonesOutline)                    */
/* ---------------------------------------------------------------------- */

struct NormalDepthVertex
{
    float4 HPosition   : POSITION;
    float3 WorldNormal : TEXCOORD0;
    float3 EyeVec      : TEXCOORD1;
};

NormalDepthVertex NormalDepthVS(AppVertex IN)
{
    NormalDepthVertex OUT;
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.WorldNormal = WorldNormal(IN.Normal);
    OUT.EyeVec = EyePosition() - WorldPosition(IN.Position);
    return OUT;
}

// rgb = world normal * 0.5 + 0.5, a = eye distance / DepthRange
float4 NormalDepthPS(NormalDepthVertex IN) : COLOR0
{
    float3 N = normalize(IN.WorldNormal);
    float depth = length(IN.EyeVec) / DepthRange;
    return float4(N * 0.5 + 0.5, saturate(depth));
}

static const float2 SOBEL_OFFSETS[9] =
{
    float2(-1.0, -1.0), float2(0.0, -1.0), float2(1.0, -1.0),
    float2(-1.0,  0.0), float2(0.0,  0.0), float2(1.0,  0.0),
    float2(-1.0,  1.0), float2(0.0,  1.0), float2(1.0,  1.0)
};

static const float SOBEL_X[9] =
{
    -1.0, 0.0, 1.0,
    -2.0, 0.0, 2.0,
    -1.0, 0.0, 1.0
};

static const float SOBEL_Y[9] =
{
    -1.0, -2.0, -1.0,
     0.0,  0.0,  0.0,
     1.0,  2.0,  1.0
};

float4 OutlinePS(QuadVertexOutput IN) : COLOR0
{
    float2 texel = TexelSize(1.0);
    float4 gx = 0.0;
    float4 gy = 0.0;
    [unroll]
    for (int i = 0; i < 9; i++)
    {
        float4 s = tex2D(NormalDepthSampler, IN.UV + SOBEL_OFFSETS[i] * texel);
        gx += SOBEL_X[i] * s;
        gy += SOBEL_Y[i] * s;
    }
    // normals were packed * 0.5: undo it for the gradient magnitude
    float normalEdge = 2.0 * sqrt(dot(gx.rgb, gx.rgb) + dot(gy.rgb, gy.rgb));
    float depthEdge = sqrt(gx.a * gx.a + gy.a * gy.a);
    float edge = max(normalEdge * NormalSensitivity, depthEdge * DepthSensitivity);
    float outline = step(EdgeThreshold, edge);

    float3 color = tex2D(ColorSampler, IN.UV).rgb;
    return float4(lerp(color, OutlineColor, outline), 1.0);
}

/* ---------------------------------------------------------------------- */
/* Back-face extrusion outline (TonesSilhouette)                           */
/* ---------------------------------------------------------------------- */

float4 SilhouetteVS(AppVertex IN) : POSITION
{
    float4 P = float4(IN.Position.xyz + normalize(IN.Normal) * OutlineWidth, 1.0);
    return mul(P, WorldViewProj);
}

float4 SilhouettePS() : COLOR0
{
    return float4(OutlineColor, 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique TwoTones
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ToonVS();
        PixelShader = compile ps_3_0 ToonPS(2, TwoToneShadow);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique ThreeTones
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ToonVS();
        PixelShader = compile ps_3_0 ToonPS(3, ThreeToneShadow);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique TonesOutline
<
    string Script =
        "Pass=Toon;"
        "Pass=NormalDepth;"
        "Pass=Outline;";
>
{
    pass Toon
    <
        string Script =
            "RenderColorTarget0=ColorTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "ClearSetColor=BackgroundColor;"
            "ClearSetDepth=ClearDepth;"
            "Clear=Color;"
            "Clear=Depth;"
            "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ToonVS();
        PixelShader = compile ps_3_0 ToonPS(3, ThreeToneShadow);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass NormalDepth
    <
        string Script =
            "RenderColorTarget0=NormalDepthTexture;"
            "RenderDepthStencilTarget=SceneDepth;"
            "ClearSetColor=NormalDepthClear;"
            "ClearSetDepth=ClearDepth;"
            "Clear=Color;"
            "Clear=Depth;"
            "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 NormalDepthVS();
        PixelShader = compile ps_3_0 NormalDepthPS();
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }

    pass Outline
    <
        string Script =
            "RenderColorTarget0=;"
            "RenderDepthStencilTarget=;"
            "Draw=Buffer;";
    >
    {
        VertexShader = compile vs_3_0 QuadVS(1.0);
        PixelShader = compile ps_3_0 OutlinePS();
        ZEnable = false;
        ZWriteEnable = false;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique TonesSilhouette
<
    string Script =
        "Pass=Silhouette;"
        "Pass=Toon;";
>
{
    // back faces only (D3D front faces are clockwise: CullMode = CW culls them)
    pass Silhouette
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 SilhouetteVS();
        PixelShader = compile ps_3_0 SilhouettePS();
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = CW;
    }

    pass Toon
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 ToonVS();
        PixelShader = compile ps_3_0 ToonPS(3, ThreeToneShadow);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = CCW;
    }
}
