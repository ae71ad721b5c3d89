/*
 * single_texture.fx -- Texturing demo "A_GlobalSingle"
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Textures": a texture is a function that maps a coordinate to a colour,
 *   color = T(coord)
 * here the earth image mapped over a sphere, with two sampling configurations
 * (Nearest Filter / Linear Filter).
 *
 * Techniques
 *   NearestFilter      MinFilter = MagFilter = Point, no mip-maps
 *   LinearFilter       MinFilter = MagFilter = Linear, MipFilter = Linear (trilinear)
 *   AnisotropicFilter  anisotropic minification (MaxAnisotropy = 8) over linear mip-maps
 */

#include "include/common.fxh"

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=LinearFilter;";
> = 0.8;

float TextureTiling
<
    string UIName = "Texture Tiling";
    string UIWidget = "slider";
    float UIMin = 0.25;
    float UIMax = 16.0;
    float UIStep = 0.25;
> = 1.0;

float3 TintColor
<
    string UIName = "Tint";
    string UIWidget = "Color";
> = {1.0, 1.0, 1.0};

texture ColorTexture : DIFFUSE
<
    string ResourceName = "textures/earth.png";
    string ResourceType = "2D";
    string UIName = "Color Texture";
>;

sampler2D NearestSampler = sampler_state
{
    Texture = <ColorTexture>;
    MinFilter = Point;
    MagFilter = Point;
    MipFilter = None;
    AddressU = Wrap;
    AddressV = Wrap;
};

sampler2D LinearSampler = sampler_state
{
    Texture = <ColorTexture>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

sampler2D AnisotropicSampler = sampler_state
{
    Texture = <ColorTexture>;
    MinFilter = Anisotropic;
    MagFilter = Linear;
    MipFilter = Linear;
    MaxAnisotropy = 8;
    AddressU = Wrap;
    AddressV = Wrap;
};

struct TexturedVertex
{
    float4 HPosition : POSITION;
    float2 UV        : TEXCOORD0;
};

TexturedVertex TextureVS(AppVertex IN)
{
    TexturedVertex OUT;
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.UV = MeshUV(IN.UV) * TextureTiling;
    return OUT;
}

float4 TexturePS(TexturedVertex IN, uniform sampler2D colorSampler) : COLOR0
{
    float4 texel = tex2D(colorSampler, IN.UV);
    return float4(texel.rgb * TintColor, 1.0);
}

technique NearestFilter
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 TextureVS();
        PixelShader = compile ps_3_0 TexturePS(NearestSampler);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique LinearFilter
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 TextureVS();
        PixelShader = compile ps_3_0 TexturePS(LinearSampler);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique AnisotropicFilter
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 TextureVS();
        PixelShader = compile ps_3_0 TexturePS(AnisotropicSampler);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
