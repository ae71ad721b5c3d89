/*
 * multitexture.fx -- Multi-Texturing demo "B_Multitexture"
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Multi-Texturing": combining textures,
 *
 *   MT[n](coord) = sum_{i=1..n} T_i(coord) * alpha_i
 *
 * MT = multi-texture access, T_i = access to texture i, alpha_i = its weight.
 * Each layer has its own tiling factor applied to the coordinate.
 *
 * Techniques
 *   WeightedSum2            n = 2 (earth, brick)
 *   WeightedSum4            n = 4 (earth, brick, rock, photo)
 *   WeightedSum4Normalized  n = 4, divided by sum(alpha_i) so the weights act as proportions
 */

#include "include/common.fxh"

#define MAX_LAYERS 4

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=WeightedSum4;";
> = 0.8;

/* ---------------------------------------------------------------------- */
/* Weights and tiling                                                      */
/* ---------------------------------------------------------------------- */

float Alpha1
<
    string UIName = "Weight alpha 1 (earth)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.4;

float Alpha2
<
    string UIName = "Weight alpha 2 (brick)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.3;

float Alpha3
<
    string UIName = "Weight alpha 3 (rock)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.2;

float Alpha4
<
    string UIName = "Weight alpha 4 (photo)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.1;

float Tiling1
<
    string UIName = "Tiling 1";
    string UIWidget = "slider";
    float UIMin = 0.25;
    float UIMax = 16.0;
    float UIStep = 0.25;
> = 1.0;

float Tiling2
<
    string UIName = "Tiling 2";
    string UIWidget = "slider";
    float UIMin = 0.25;
    float UIMax = 16.0;
    float UIStep = 0.25;
> = 4.0;

float Tiling3
<
    string UIName = "Tiling 3";
    string UIWidget = "slider";
    float UIMin = 0.25;
    float UIMax = 16.0;
    float UIStep = 0.25;
> = 2.0;

float Tiling4
<
    string UIName = "Tiling 4";
    string UIWidget = "slider";
    float UIMin = 0.25;
    float UIMax = 16.0;
    float UIStep = 0.25;
> = 1.0;

/* ---------------------------------------------------------------------- */
/* Textures                                                                */
/* ---------------------------------------------------------------------- */

texture LayerTexture1
<
    string ResourceName = "textures/earth.png";
    string ResourceType = "2D";
    string UIName = "Texture 1";
>;

texture LayerTexture2
<
    string ResourceName = "textures/brick_color.png";
    string ResourceType = "2D";
    string UIName = "Texture 2";
>;

texture LayerTexture3
<
    string ResourceName = "textures/rock_color.png";
    string ResourceType = "2D";
    string UIName = "Texture 3";
>;

texture LayerTexture4
<
    string ResourceName = "textures/photo.png";
    string ResourceType = "2D";
    string UIName = "Texture 4";
>;

sampler2D LayerSampler1 = sampler_state
{
    Texture = <LayerTexture1>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

sampler2D LayerSampler2 = sampler_state
{
    Texture = <LayerTexture2>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

sampler2D LayerSampler3 = sampler_state
{
    Texture = <LayerTexture3>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

sampler2D LayerSampler4 = sampler_state
{
    Texture = <LayerTexture4>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
    AddressU = Wrap;
    AddressV = Wrap;
};

/* ---------------------------------------------------------------------- */
/* Shaders                                                                 */
/* ---------------------------------------------------------------------- */

struct MultiTexVertex
{
    float4 HPosition : POSITION;
    float2 UV        : TEXCOORD0;
};

MultiTexVertex MultiTexVS(AppVertex IN)
{
    MultiTexVertex OUT;
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.UV = MeshUV(IN.UV);
    return OUT;
}

float4 MultiTexPS(MultiTexVertex IN, uniform int numLayers, uniform bool normalizeWeights) : COLOR0
{
    // T_i(coord); layers beyond numLayers are never read and get optimised away
    float4 layers[MAX_LAYERS] = {
        tex2D(LayerSampler1, IN.UV * Tiling1),
        tex2D(LayerSampler2, IN.UV * Tiling2),
        tex2D(LayerSampler3, IN.UV * Tiling3),
        tex2D(LayerSampler4, IN.UV * Tiling4)
    };
    float alpha[MAX_LAYERS] = { Alpha1, Alpha2, Alpha3, Alpha4 };

    float4 sum = 0.0;
    float weightSum = 0.0;
    [unroll]
    for (int i = 0; i < numLayers; i++)
    {
        sum += layers[i] * alpha[i];
        weightSum += alpha[i];
    }
    if (normalizeWeights)
        sum /= max(weightSum, 0.0001);
    return float4(sum.rgb, 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique WeightedSum2
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 MultiTexVS();
        PixelShader = compile ps_3_0 MultiTexPS(2, false);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique WeightedSum4
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 MultiTexVS();
        PixelShader = compile ps_3_0 MultiTexPS(4, false);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique WeightedSum4Normalized
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 MultiTexVS();
        PixelShader = compile ps_3_0 MultiTexPS(4, true);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
