#version 330 core

struct DirLight
{
    vec3 dir;
    vec3 color;
};

struct Ambient
{
    vec3 color;
};

struct Accumulator
{
    vec3 sum;
};

uniform DirLight g_sun;
uniform Ambient g_sky;

in vec4 v_NORMAL0;
layout(location = 0) out vec4 o_COLOR0;

void Accumulator_Add(inout Accumulator u_this, vec3 x)
{
    u_this.sum += x;
}

vec3 Ambient_Shade(Ambient u_this, vec3 n)
{
    return u_this.color;
}

vec3 DirLight_Shade(DirLight u_this, vec3 n)
{
    return u_this.color * vec3(clamp(dot(n, u_this.dir), 0.0, 1.0));
}

vec4 PS(vec3 n)
{
    Accumulator acc;
    acc.sum = vec3(0.0);
    Accumulator_Add(acc, DirLight_Shade(g_sun, normalize(n)));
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
