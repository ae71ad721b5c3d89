#version 450

struct VOut
{
    vec4 pos;
    vec2 uv;
    vec3 dir;
};

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    mat4 WorldViewProj;
};

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
layout(location = 2) in vec3 a_NORMAL0;
layout(location = 0) out vec4 v_TEXCOORD0;
layout(location = 1) out vec4 v_TEXCOORD1;

VOut VS(vec4 p, vec2 uv, vec3 n)
{
    VOut o;
    o.pos = (WorldViewProj * p);
    o.uv = uv;
    o.dir = n;
    return o;
}

void main()
{
    vec4 fxc_p;
    fxc_p = a_POSITION0;
    vec2 fxc_uv;
    fxc_uv = a_TEXCOORD0;
    vec3 fxc_n;
    fxc_n = a_NORMAL0;
    VOut fxc_result = VS(fxc_p, fxc_uv, fxc_n);
    gl_Position = fxc_result.pos;
    v_TEXCOORD0 = vec4(fxc_result.uv, 0.0, 1.0);
    v_TEXCOORD1 = vec4(fxc_result.dir, 1.0);
    gl_Position.y = -gl_Position.y;
}
