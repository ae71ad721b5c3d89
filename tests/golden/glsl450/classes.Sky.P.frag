#version 450

struct Ambient
{
    vec3 color;
};

struct Accumulator
{
    vec3 sum;
};

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    Ambient g_sky;
};

layout(location = 0) in vec4 v_NORMAL0;
layout(location = 0) out vec4 o_COLOR0;

void Accumulator_Add(inout Accumulator u_this, vec3 x)
{
    u_this.sum += x;
}

vec3 Ambient_Shade(Ambient u_this, vec3 n)
{
    return u_this.color;
}

vec4 PS(vec3 n)
{
    Accumulator acc;
    acc.sum = vec3(0.0);
    Accumulator_Add(acc, Ambient_Shade(g_sky, normalize(n)));
    Accumulator_Add(acc, Ambient_Shade(g_sky, n));
    return vec4(acc.sum, 1);
}

void main()
{
    vec3 fxc_n;
    fxc_n = v_NORMAL0.xyz;
    vec4 fxc_result = PS(fxc_n);
    o_COLOR0 = fxc_result;
}
