/*
 * include/common.fxh -- shared declarations of the fxc demo effects
 *
 * Demos of "Creating Photorealistic and Non-Photorealistic Effects for Games"
 * (B. P. Evangelista, A. R. Silva, UFMG). Included by the object (material)
 * effects with  #include "include/common.fxh".
 *
 * Contents
 *   - host-bound SAS transforms (row-vector convention: p' = mul(p, M))
 *   - the application vertex layout (POSITION, NORMAL, TEXCOORD0, TANGENT, BINORMAL)
 *   - lighting helpers of the lecture:
 *       I_total    = I_ambient + sum over lights (I_diffuse + I_specular)
 *       I_diffuse  = Kd * Ld * (N.L)
 *       I_specular = Ks * Is * (R.V)^shininess      (Phong, R = reflect(-L, N))
 *       I_specular = Ks * Is * (N.H)^shininess      (Blinn-Phong, H = normalize(L + V))
 *   - attenuation:  Max((range - d) / range, 0)^2   and   1 / (a + b d + c d^2)
 *   - Schlick's Fresnel approximation  F = F0 + (1 - F0) (1 - cos)^5
 *   - YIQ luma  Y = 0.299 R + 0.587 G + 0.114 B
 *
 * Texture-coordinate convention: the preview meshes carry OpenGL-style UVs
 * (v = 0 at the bottom of the image), as FX Composer's NVIDIA library expects,
 * so FLIP_TEXTURE_Y turns them into Direct3D UVs (0,0 = top-left texel).
 * Define NO_FLIP_TEXTURE_Y before the include to keep the mesh UVs as they are.
 * TextureSpaceBinormal() follows the flip, so the tangent frame (T, B, N)
 * always has x = increasing u, y = increasing (Direct3D) v, z = the normal.
 */

#ifndef FXC_DEMO_COMMON_FXH
#define FXC_DEMO_COMMON_FXH

#ifndef NO_FLIP_TEXTURE_Y
#define FLIP_TEXTURE_Y
#endif

#define PI      3.14159265
#define TWO_PI  6.28318531

/* ---------------------------------------------------------------------- */
/* Host-bound transforms (DXSAS semantics)                                 */
/* ---------------------------------------------------------------------- */

float4x4 World                 : World                 < string UIWidget = "None"; >;
float4x4 WorldInverseTranspose : WorldInverseTranspose < string UIWidget = "None"; >;
float4x4 ViewInverse           : ViewInverse           < string UIWidget = "None"; >;
float4x4 WorldViewProj         : WorldViewProjection   < string UIWidget = "None"; >;

/* ---------------------------------------------------------------------- */
/* Application vertex                                                      */
/* ---------------------------------------------------------------------- */

struct AppVertex
{
    float4 Position : POSITION;
    float3 Normal   : NORMAL;
    float2 UV       : TEXCOORD0;
    float3 Tangent  : TANGENT0;
    float3 Binormal : BINORMAL0;
};

/* ---------------------------------------------------------------------- */
/* Transform helpers                                                       */
/* ---------------------------------------------------------------------- */

// Eye position in world space: row 3 of the inverse view matrix.
float3 EyePosition()
{
    return ViewInverse[3].xyz;
}

float3 WorldPosition(float4 objectPos)
{
    return mul(objectPos, World).xyz;
}

// Normals go through the inverse transpose: n' = n (W^-1)^T  (row vectors).
float3 WorldNormal(float3 objectNormal)
{
    return normalize(mul(float4(objectNormal, 0.0), WorldInverseTranspose).xyz);
}

float3 WorldTangent(float3 objectTangent)
{
    return normalize(mul(objectTangent, (float3x3)World));
}

// Mesh UV -> Direct3D UV.
float2 MeshUV(float2 uv)
{
#ifdef FLIP_TEXTURE_Y
    return float2(uv.x, 1.0 - uv.y);
#else
    return uv;
#endif
}

// The binormal that points towards increasing (Direct3D) v.
float3 TextureSpaceBinormal(float3 binormal)
{
#ifdef FLIP_TEXTURE_Y
    return -binormal;
#else
    return binormal;
#endif
}

/* ---------------------------------------------------------------------- */
/* Lighting (the lecture's phongLighting, with the material as arguments)  */
/* ---------------------------------------------------------------------- */

// N, L, V normalised; L points to the light, V points to the eye.
void phongLighting(in float3 normal, in float3 lightVec, in float3 eyeVec,
                   in float3 lightColor, in float3 kd, in float3 ks, in float shininess,
                   out float3 diffuseColor, out float3 specularColor)
{
    float diffuseInt = saturate(dot(normal, lightVec));
    diffuseColor = diffuseInt * kd * lightColor;

    float3 reflectVec = reflect(-lightVec, normal);
    float specularInt = saturate(dot(reflectVec, eyeVec));
    specularInt = pow(specularInt, shininess);
    // no highlight on the side facing away from the light
    specularInt *= step(0.0, dot(normal, lightVec));
    specularColor = specularInt * ks * lightColor;
}

void blinnPhongLighting(in float3 normal, in float3 lightVec, in float3 eyeVec,
                        in float3 lightColor, in float3 kd, in float3 ks, in float shininess,
                        out float3 diffuseColor, out float3 specularColor)
{
    float diffuseInt = saturate(dot(normal, lightVec));
    diffuseColor = diffuseInt * kd * lightColor;

    float3 halfVec = normalize(lightVec + eyeVec);
    float specularInt = pow(saturate(dot(normal, halfVec)), shininess);
    specularInt *= step(0.0, dot(normal, lightVec));
    specularColor = specularInt * ks * lightColor;
}

// Lecture: attenuation = pow(saturate((lightRadius - lightDistance) / lightRadius), 2)
float rangeAttenuation(float lightDistance, float lightRadius)
{
    float attenuation = saturate((lightRadius - lightDistance) / lightRadius);
    return attenuation * attenuation;
}

// Classic constant / linear / quadratic attenuation 1 / (a + b d + c d^2), k = (a, b, c).
float polynomialAttenuation(float d, float3 k)
{
    return 1.0 / (k.x + k.y * d + k.z * d * d);
}

// Schlick: F = F0 + (1 - F0) (1 - cos(theta))^power  (power = 5 in Schlick's paper).
float schlickFresnel(float cosTheta, float f0, float power)
{
    return f0 + (1.0 - f0) * pow(1.0 - saturate(cosTheta), power);
}

/* ---------------------------------------------------------------------- */
/* Colour helpers                                                          */
/* ---------------------------------------------------------------------- */

static const float3 LUMA_YIQ = float3(0.299, 0.587, 0.114);

float lumaYIQ(float3 c)
{
    return dot(c, LUMA_YIQ);
}

#endif /* FXC_DEMO_COMMON_FXH */
