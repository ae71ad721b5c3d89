/*
 * include/tangent_space.fxh -- shared part of the detailed-surface demos
 * (normal, offset parallax, relief / parallax occlusion and cone step mapping)
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Simulation of Detailed Surfaces". Include after include/common.fxh.
 *
 * Vertex shader (the lecture's "Normal Mapping Shader"): transform the view
 * and light vectors to the tangent space,
 *
 *   tangentMap = transpose(mul(float3x3(T, B, N), World))
 *   eyeVec     = mul(eye - P,      tangentMap)     (surface -> eye)
 *   lightVec   = mul(lightPos - P, tangentMap)     (surface -> light)
 *
 * i.e. each vector's components along T, B and N. B is the binormal of the
 * *texture* frame (TextureSpaceBinormal): x grows with u, y with (Direct3D) v,
 * so a texture-space offset d moves the texture coordinate by d.xy.
 *
 * Normal maps store n * 0.5 + 0.5 in that frame (x = +u to the right,
 * y = +v down the image, z = out of the surface: "Direct3D-style" maps).
 * Height maps store the height in red (1 = top of the surface); the ray
 * marchers use depth = 1 - height.
 *
 * Pixel shader: Phong with the normal read from the normal map,
 *   I = Ka C + C Ld (N.L) + Ks Is (R.V)^shininess     (C = colour texture)
 */

#ifndef FXC_DEMO_TANGENT_SPACE_FXH
#define FXC_DEMO_TANGENT_SPACE_FXH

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
> = {0.15, 0.15, 0.15};

float3 SpecularColor : SPECULAR
<
    string UIName = "Specular (Ks)";
    string UIWidget = "Color";
> = {0.35, 0.35, 0.35};

float Shininess : SPECULARPOWER
<
    string UIName = "Shininess";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 256.0;
    float UIStep = 1.0;
> = 24.0;

float TextureTiling
<
    string UIName = "Texture Tiling";
    string UIWidget = "slider";
    float UIMin = 0.25;
    float UIMax = 16.0;
    float UIStep = 0.25;
> = 2.0;

struct TangentSpaceVertex
{
    float4 HPosition : POSITION;
    float2 UV        : TEXCOORD0;
    float3 EyeVec    : TEXCOORD1;   // surface -> eye, tangent space
    float3 LightVec  : TEXCOORD2;   // surface -> light, tangent space
};

TangentSpaceVertex TangentSpaceVS(AppVertex IN)
{
    TangentSpaceVertex OUT;
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.UV = MeshUV(IN.UV) * TextureTiling;

    // Tangent space (Tangent, binormal, normal)
    float3x3 tangentMap = float3x3(IN.Tangent, TextureSpaceBinormal(IN.Binormal), IN.Normal);
    tangentMap = transpose(mul(tangentMap, (float3x3)World));

    // View and light vectors
    float3 vertexPos = WorldPosition(IN.Position);
    OUT.EyeVec = mul(EyePosition() - vertexPos, tangentMap);
    OUT.LightVec = mul(LightPosition - vertexPos, tangentMap);
    return OUT;
}

// Normal from a normal map texel: [0,1] -> [-1,1], xy scaled by `bumpiness`.
float3 unpackNormal(float4 texel, float bumpiness)
{
    float3 n = texel.xyz * 2.0 - 1.0;
    n.xy *= bumpiness;
    return normalize(n);
}

// n, l, v normalised, tangent space; v points to the eye.
float3 phongShading(float3 n, float3 l, float3 v, float3 color)
{
    float3 diffuse, specular;
    phongLighting(n, l, v, LightColor, color, SpecularColor, Shininess, diffuse, specular);
    return AmbientColor * color + diffuse + specular;
}

#endif /* FXC_DEMO_TANGENT_SPACE_FXH */
