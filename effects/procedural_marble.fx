/*
 * procedural_marble.fx -- Procedural Texture demo "D_ProceduralMarble"
 *
 * Lecture: "Creating Photorealistic and Non-Photorealistic Effects for Games",
 * section "Procedural Textures": marble generated from one 3-D noise function
 * (Perlin, 85) that maps the marble structure over space (a solid texture):
 *
 *   float3 procedural_marble3D(float3 pnt) {
 *       y = pnt.y * p4 + p3 + p2 * noise(pnt, p1);
 *       y = sin(y * M_PI);
 *       return marble_color(y);
 *   }
 *
 * Noise, written here in HLSL (no noise texture): Perlin's improved gradient
 * noise in 3-D -- lattice hash through a permutation, one of 12 edge gradients
 * per lattice corner, quintic fade 6t^5 - 15t^4 + 10t^3, trilinear blend. The
 * permutation table is replaced by the permutation polynomial
 * P(x) = (34 x^2 + x) mod 289 (a permutation of 0..288), so the hash is
 * P(P(P(X) + Y) + Z) exactly as Perlin indexes his table.
 *
 *   fbm(p)        = sum_o  noise(2^o p) / 2^o
 *   turbulence(p) = sum_o |noise(2^o p)| / 2^o
 *   marble        = sin((x * frequency + power * turbulence(p)) * PI)
 *
 * marble_color(y): veins where the sine crosses zero,
 *   vein = (1 - |y|)^sharpness,  color = lerp(base, veinColor, vein),
 * lit with Phong (N.L, (R.V)^n) by one directional light.
 *
 * Techniques
 *   Marble         sin(x + turbulence) marble
 *   MarbleLecture  the lecture's procedural_marble3D with p1..p4 (fBm noise)
 *   Noise          the fBm noise itself, 0.5 + 0.5 * fbm(p)
 */

#include "include/common.fxh"

#define MAX_OCTAVES 8

float Script : STANDARDSGLOBAL
<
    string UIWidget = "none";
    string ScriptClass = "object";
    string ScriptOrder = "standard";
    string ScriptOutput = "color";
    string Script = "Technique=Marble;";
> = 0.8;

/* ---------------------------------------------------------------------- */
/* Tweakables                                                              */
/* ---------------------------------------------------------------------- */

float3 LightDirection : DIRECTION
<
    string Object = "DirectionalLight0";
    string Space = "World";
    string UIName = "Light Direction";
> = {0.5, -0.7, -0.5};

float3 LightColor : COLOR
<
    string Object = "DirectionalLight0";
    string UIName = "Light Color";
    string UIWidget = "Color";
> = {1.0, 1.0, 1.0};

float3 BaseColor
<
    string UIName = "Marble Base Color";
    string UIWidget = "Color";
> = {0.92, 0.90, 0.86};

float3 VeinColor
<
    string UIName = "Marble Vein Color";
    string UIWidget = "Color";
> = {0.20, 0.22, 0.30};

float Ambient
<
    string UIName = "Ambient";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.25;

float SpecularIntensity
<
    string UIName = "Specular (Ks)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 1.0;
    float UIStep = 0.01;
> = 0.4;

float Shininess : SPECULARPOWER
<
    string UIName = "Shininess";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 256.0;
    float UIStep = 1.0;
> = 40.0;

float NoiseScale
<
    string UIName = "Noise Scale (space -> noise)";
    string UIWidget = "slider";
    float UIMin = 0.1;
    float UIMax = 16.0;
    float UIStep = 0.1;
> = 2.0;

int Octaves
<
    string UIName = "Octaves";
    string UIWidget = "slider";
    int UIMin = 1;
    int UIMax = 8;
    int UIStep = 1;
> = 5;

float StripeFrequency
<
    string UIName = "Stripe Frequency";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 8.0;
    float UIStep = 0.05;
> = 1.5;

float TurbulencePower
<
    string UIName = "Turbulence Power";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 10.0;
    float UIStep = 0.05;
> = 1.5;

float VeinSharpness
<
    string UIName = "Vein Sharpness";
    string UIWidget = "slider";
    float UIMin = 1.0;
    float UIMax = 32.0;
    float UIStep = 0.5;
> = 6.0;

float MarbleP1
<
    string UIName = "p1 (noise frequency)";
    string UIWidget = "slider";
    float UIMin = 0.1;
    float UIMax = 8.0;
    float UIStep = 0.05;
> = 1.0;

float MarbleP2
<
    string UIName = "p2 (noise amplitude)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 8.0;
    float UIStep = 0.05;
> = 1.5;

float MarbleP3
<
    string UIName = "p3 (phase)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 2.0;
    float UIStep = 0.01;
> = 0.0;

float MarbleP4
<
    string UIName = "p4 (stripe frequency)";
    string UIWidget = "slider";
    float UIMin = 0.0;
    float UIMax = 8.0;
    float UIStep = 0.05;
> = 2.0;

/* ---------------------------------------------------------------------- */
/* Perlin noise                                                            */
/* ---------------------------------------------------------------------- */

float mod289(float x)
{
    return x - floor(x * (1.0 / 289.0)) * 289.0;
}

float3 mod289(float3 x)
{
    return x - floor(x * (1.0 / 289.0)) * 289.0;
}

// Permutation of 0..288: P(x) = (34 x^2 + x) mod 289 (all values stay exact in float).
float permute(float x)
{
    x = mod289(x);
    return mod289((34.0 * x + 1.0) * x);
}

// Perlin's grad(hash, x, y, z): the low 4 bits of the hash pick one of the
// 12 cube-edge gradients (with 4 repeated) and return its dot product with p.
float grad(float hash, float3 p)
{
    float h = hash - floor(hash * (1.0 / 16.0)) * 16.0;   // h & 15
    float bit0 = step(0.5, frac(h * 0.5));                // h & 1
    float bit1 = step(0.5, frac(h * 0.25));               // h & 2
    float u = (h < 8.0) ? p.x : p.y;
    float v = (h < 4.0) ? p.y : (((h >= 12.0) && (bit0 < 0.5)) ? p.x : p.z);   // h == 12 || h == 14
    return ((bit0 < 0.5) ? u : -u) + ((bit1 < 0.5) ? v : -v);
}

float3 fade(float3 t)
{
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
}

// 3-D gradient noise, about -1..1.
float perlinNoise(float3 p)
{
    float3 cell = floor(p);
    float3 f = p - cell;
    float3 P = mod289(cell);
    float3 u = fade(f);

    // Perlin's hashing: A = p[X] + Y, AA = p[A] + Z, ...
    float A  = permute(P.x) + P.y;
    float AA = permute(A) + P.z;
    float AB = permute(A + 1.0) + P.z;
    float B  = permute(P.x + 1.0) + P.y;
    float BA = permute(B) + P.z;
    float BB = permute(B + 1.0) + P.z;

    float n000 = grad(permute(AA),       f);
    float n100 = grad(permute(BA),       f - float3(1.0, 0.0, 0.0));
    float n010 = grad(permute(AB),       f - float3(0.0, 1.0, 0.0));
    float n110 = grad(permute(BB),       f - float3(1.0, 1.0, 0.0));
    float n001 = grad(permute(AA + 1.0), f - float3(0.0, 0.0, 1.0));
    float n101 = grad(permute(BA + 1.0), f - float3(1.0, 0.0, 1.0));
    float n011 = grad(permute(AB + 1.0), f - float3(0.0, 1.0, 1.0));
    float n111 = grad(permute(BB + 1.0), f - float3(1.0, 1.0, 1.0));

    return lerp(lerp(lerp(n000, n100, u.x), lerp(n010, n110, u.x), u.y),
                lerp(lerp(n001, n101, u.x), lerp(n011, n111, u.x), u.y),
                u.z);
}

// Fractal sums over octaves: abs = false gives fBm, abs = true turbulence.
float fractalNoise(float3 p, int octaves, bool useAbs)
{
    float sum = 0.0;
    float amplitude = 1.0;
    float frequency = 1.0;
    [loop]
    for (int o = 0; o < MAX_OCTAVES; o++)
    {
        if (o < octaves)
        {
            float n = perlinNoise(p * frequency);
            sum += (useAbs ? abs(n) : n) * amplitude;
        }
        amplitude *= 0.5;
        frequency *= 2.0;
    }
    return sum;
}

float fbm(float3 p)
{
    return fractalNoise(p, Octaves, false);
}

float turbulence(float3 p)
{
    return fractalNoise(p, Octaves, true);
}

/* ---------------------------------------------------------------------- */
/* Marble                                                                  */
/* ---------------------------------------------------------------------- */

float3 marble_color(float y)
{
    float vein = pow(1.0 - abs(y), VeinSharpness);
    return lerp(BaseColor, VeinColor, vein);
}

float3 procedural_marble3D(float3 pnt)
{
    float y;
    y = pnt.y * MarbleP4 + MarbleP3 + MarbleP2 * fbm(pnt * MarbleP1);
    y = sin(y * PI);
    return marble_color(y);
}

float3 turbulent_marble3D(float3 pnt)
{
    float y = pnt.x * StripeFrequency + TurbulencePower * turbulence(pnt);
    y = sin(y * PI);
    return marble_color(y);
}

/* ---------------------------------------------------------------------- */
/* Shaders                                                                 */
/* ---------------------------------------------------------------------- */

struct MarbleVertex
{
    float4 HPosition   : POSITION;
    float3 NoisePos    : TEXCOORD0;   // object space: the texture sticks to the object
    float3 WorldNormal : TEXCOORD1;
    float3 EyeVec      : TEXCOORD2;
};

MarbleVertex MarbleVS(AppVertex IN)
{
    MarbleVertex OUT;
    OUT.HPosition = mul(IN.Position, WorldViewProj);
    OUT.NoisePos = IN.Position.xyz * NoiseScale;
    OUT.WorldNormal = WorldNormal(IN.Normal);
    OUT.EyeVec = EyePosition() - WorldPosition(IN.Position);
    return OUT;
}

float3 shade(float3 albedo, MarbleVertex IN)
{
    float3 N = normalize(IN.WorldNormal);
    float3 L = normalize(-LightDirection);
    float3 V = normalize(IN.EyeVec);
    float3 diffuse, specular;
    phongLighting(N, L, V, LightColor, albedo, SpecularIntensity.xxx, Shininess,
                  diffuse, specular);
    return Ambient * albedo + diffuse + specular;
}

#define MARBLE_TURBULENT 0
#define MARBLE_LECTURE   1
#define MARBLE_NOISE     2

float4 MarblePS(MarbleVertex IN, uniform int mode) : COLOR0
{
    float3 albedo;
    if (mode == MARBLE_TURBULENT)
        albedo = turbulent_marble3D(IN.NoisePos);
    else if (mode == MARBLE_LECTURE)
        albedo = procedural_marble3D(IN.NoisePos);
    else
        albedo = (0.5 + 0.5 * fbm(IN.NoisePos)).xxx;
    return float4(shade(albedo, IN), 1.0);
}

/* ---------------------------------------------------------------------- */
/* Techniques                                                              */
/* ---------------------------------------------------------------------- */

technique Marble
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 MarbleVS();
        PixelShader = compile ps_3_0 MarblePS(MARBLE_TURBULENT);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique MarbleLecture
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 MarbleVS();
        PixelShader = compile ps_3_0 MarblePS(MARBLE_LECTURE);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}

technique Noise
<
    string Script = "Pass=p0;";
>
{
    pass p0
    <
        string Script = "Draw=Geometry;";
    >
    {
        VertexShader = compile vs_3_0 MarbleVS();
        PixelShader = compile ps_3_0 MarblePS(MARBLE_NOISE);
        ZEnable = true;
        ZWriteEnable = true;
        AlphaBlendEnable = false;
        CullMode = None;
    }
}
