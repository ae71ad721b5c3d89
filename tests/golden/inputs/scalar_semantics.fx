// HLSL scalar semantics GLSL leaves undefined, and where fxc proves a wrapper is not needed:
// shift counts (low 5 bits), float to int / uint (Direct3D 10's ftoi / ftou), pow's special
// cases (NaN for x < 0, inf for 0^y with y < 0), f32tof16 / f16tof32 on vectors
float4 F;
float3 N;
float3 H;
float Shininess;
int Count;
uint Bits;
int4 Counts;
uint4 Halves;

struct VOut { float4 pos : SV_Position; float2 uv : TEXCOORD0; };

VOut VS(float4 p : POSITION, float2 uv : TEXCOORD0)
{
    VOut o;
    o.pos = p;
    o.uv = uv;
    return o;
}

float4 PS(VOut i) : SV_Target
{
    // shifts: a count the shader reads is masked; a constant one is masked by the compiler
    int a = Count << Bits;
    int4 b = (int4)1 << Counts;
    uint c = Bits >> 3;
    int d = Count >> 35;
    a <<= Count;
    // conversions: clamped with NaN to 0; constants folded with the same rule
    int e = (int)F.x;
    uint2 f = (uint2)F.zw;
    int3 g = int3(i.uv * 64, 1);
    int big = (int)3e9;
    int2 px = (int2)i.pos.xy;   // a pixel's coordinates: in range, converted as they are
    // pow: both cases, one of them, or none where the operands are proved in range
    float p0 = pow(F.x, F.y);
    float p1 = pow(saturate(dot(N, H)), Shininess);
    float p2 = pow(saturate(dot(N, H)), 16);
    float3 p3 = pow(F.xyz, 2.2);
    float p4 = pow(max(F.w, 1e-4), Shininess);
    // half-precision bits, per component
    uint4 h = f32tof16(F);
    float3 back = f16tof32(Halves.xyz);
    return float4(a + b.x + c + d + e + f.y + g.x + big + px.y, p0 + p1 + p2 + p4, p3.x + h.x, back.x);
}

technique Scalars
{
    pass P0
    {
        SetVertexShader(CompileShader(vs_5_0, VS()));
        SetPixelShader(CompileShader(ps_5_0, PS()));
    }
}
