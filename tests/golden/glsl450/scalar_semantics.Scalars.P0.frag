#version 450

struct VOut
{
    vec4 pos;
    vec2 uv;
};

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    vec4 F;
    vec3 N;
    vec3 H;
    float Shininess;
    int Count;
    uint Bits;
    ivec4 Counts;
    uvec4 Halves;
};

layout(location = 0) in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

int fxc_ftoi(float x)
{
    int i = int(clamp(isnan(x) ? 0.0 : x, -2147483648.0, 2147483520.0));
    return x >= 2147483648.0 ? 2147483647 : i;
}

uvec2 fxc_ftou(vec2 x)
{
    uvec2 u = uvec2(mix(vec2(0.0), min(x, 4294967040.0), greaterThan(x, vec2(0.0))));
    return u + uvec2(greaterThanEqual(x, vec2(4294967296.0))) * 255u;
}

ivec2 fxc_ftoi(vec2 x)
{
    ivec2 i = ivec2(clamp(mix(x, vec2(0.0), isnan(x)), -2147483648.0, 2147483520.0));
    return i + ivec2(greaterThanEqual(x, vec2(2147483648.0))) * 127;
}

float fxc_pow(float x, float y)
{
    float r = (x == 0.0 && y < 0.0) ? uintBitsToFloat(0x7f800000u) : pow(x, y);
    return x < 0.0 ? uintBitsToFloat(0x7fc00000u) : r;
}

float fxc_pow_nonneg(float x, float y)
{
    return (x == 0.0 && y < 0.0) ? uintBitsToFloat(0x7f800000u) : pow(x, y);
}

vec3 fxc_pow_posexp(vec3 x, vec3 y)
{
    vec3 r = pow(x, y);
    return mix(r, vec3(uintBitsToFloat(0x7fc00000u)), lessThan(x, vec3(0.0)));
}

uvec4 fxc_f32tof16(vec4 v)
{
    uint p = packHalf2x16(v.xy);
    uint q = packHalf2x16(v.zw);
    return uvec4(p & 0xFFFFu, p >> 16u, q & 0xFFFFu, q >> 16u);
}

vec3 fxc_f16tof32(uvec3 u)
{
    return vec3(unpackHalf2x16((u.x & 0xFFFFu) | (u.y << 16u)), unpackHalf2x16(u.z).x);
}

vec4 PS(VOut i)
{
    int a = Count << (Bits & 31u);
    ivec4 b = ivec4(1) << (Counts & 31);
    uint c = Bits >> 3u;
    int d = Count >> 3;
    a <<= (Count & 31);
    int e = fxc_ftoi(F.x);
    uvec2 f = fxc_ftou(F.zw);
    ivec3 g = ivec3(fxc_ftoi(i.uv * vec2(64.0)), 1);
    int big = 2147483647;
    ivec2 px = ivec2(i.pos.xy);
    float p0 = fxc_pow(F.x, F.y);
    float p1 = fxc_pow_nonneg(clamp(dot(N, H), 0.0, 1.0), Shininess);
    float p2 = pow(clamp(dot(N, H), 0.0, 1.0), 16.0);
    vec3 p3 = fxc_pow_posexp(F.xyz, vec3(2.2));
    float p4 = pow(max(F.w, 0.0001), Shininess);
    uvec4 h = fxc_f32tof16(F);
    vec3 back = fxc_f16tof32(Halves.xyz);
    return vec4(uint(a + b.x) + c + uint(d) + uint(e) + f.y + uint(g.x) + uint(big) + uint(px.y), p0 + p1 + p2 + p4, p3.x + float(h.x), back.x);
}

void main()
{
    VOut fxc_i;
    fxc_i.pos = vec4(gl_FragCoord.xyz, 1.0 / gl_FragCoord.w);
    fxc_i.uv = v_TEXCOORD0.xy;
    vec4 fxc_result = PS(fxc_i);
    o_COLOR0 = fxc_result;
}
