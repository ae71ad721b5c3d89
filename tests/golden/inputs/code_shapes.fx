// Language constructs: helpers only when used, integer semantics, vector select, switch,
// structs by value, static arrays, matrix swizzles, out parameters, legacy loop scoping
float4x4 M;
float3x4 Bones[2];
static const float Weights[3] = { 0.25, 0.5, 0.25 };
static float3 Accum;

struct Light { float3 dir; float3 color; };

void shade(Light l, float3 n, out float3 c, inout float count)
{
    c = saturate(dot(n, -l.dir)) * l.color;
    count += 1;
}

float4 VS(float4 p : POSITION, int4 idx : BLENDINDICES, inout float2 uv : TEXCOORD0) : POSITION
{
    float3 skinned = mul(Bones[idx.x], p) + mul(Bones[idx.y], p);
    return mul(float4(skinned, 1), M);
}

float4 PS(float2 uv : TEXCOORD0, float face : VFACE, float2 vpos : VPOS) : COLOR
{
    int3 q = (int3)(float3(uv, face) * 7) / 2;
    int r = q.x % 3;
    float4 v = fmod(float4(uv, -uv), 0.3);
    bool2 pick = uv > 0.5;
    float2 sel = pick ? uv : 1 - uv;
    Light l = { float3(0, 0, -1), float3(1, 1, 1) };
    float3 c;
    float n = 0;
    shade(l, normalize(float3(uv, 1)), c, n);
    for (int i = 0; i < 3; i++)
        Accum += Weights[i] * c;
    for (int i = 0; i < 2; i++)
        n += i;
    float s, co;
    sincos(uv.x, s, co);
    float k = M._m00 + M._22 + M[3].w;
    switch (r)
    {
    case 0: k += 1; break;
    case 1:
    case 2: k -= 1;
    default: break;
    }
    return float4(sel, s + co + k + n, q.y) + v + float4(Accum, r) + lit(0.5, 0.5, 8) * (vpos.x > 10);
}

technique Shapes
{
    pass P0
    {
        VertexShader = compile vs_3_0 VS();
        PixelShader = compile ps_3_0 PS();
    }
}
