/*
 * normal_mapping.fx -- Normal Mapping demo (tangent space)
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Normal Mapping": the surface normals are stored in a texture (XYZ in
 * RGB) and lighting is computed in tangent space (T, B, N), which makes the
 * normal map independent of the surface.
 *
 *   vertex:  eyeVec, lightVec -> tangent space: v_ts = (v.T, v.B, v.N)
 *   pixel:   n = normalize(tex2D(normalMap, uv).xyz * 2 - 1)
 *            I = Ka C + C Ld (n.l) + Ks Is (r.v)^shininess,  r = reflect(-l, n)
 *
 * (see include/tangent_space.fxh for the frame and texture conventions)
 *
 * Techniques
 *   NormalMapping  Phong with the normal-map normal
 *   VertexNormal   the same shader with n = (0, 0, 1): the flat geometric normal
 */

#include "include/common.fxh"
#include "include/tangent_space.fxh"

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=NormalMapping;";
> = 0.8;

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

float4 NormalMapPS(TangentSpaceVertex IN, uniform bool useNormalMap) : COLOR0
{
    // View and Light vector
    float3 v = normalize(IN.EyeVec);
    float3 l = normalize(IN.LightVec);

    // Diffuse and Normal texture
    float3 color = tex2D(ColorSampler, IN.UV).rgb;
    float3 n = float3(0.0, 0.0, 1.0);
    if (useNormalMap)
        n = unpackNormal(tex2D(NormalSampler, IN.UV), Bumpiness);

    return float4(phongShading(n, l, v, color), 1.0);
}

technique NormalMapping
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
        PixelShader = compile ps_3_0 NormalMapPS(true);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique VertexNormal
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
        PixelShader = compile ps_3_0 NormalMapPS(false);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
