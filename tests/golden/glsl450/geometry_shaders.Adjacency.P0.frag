#version 450

struct V
{
    vec4 pos;
    vec2 uv;
};

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    mat4 WorldViewProjection;
};

layout(location = 0) in vec4 g_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

vec4 PS(V i)
{
    return vec4(i.uv, 0, 1);
}

void main()
{
    V fxc_i;
    fxc_i.pos = vec4(gl_FragCoord.xyz, 1.0 / gl_FragCoord.w);
    fxc_i.uv = g_TEXCOORD0.xy;
    vec4 fxc_result = PS(fxc_i);
    o_COLOR0 = fxc_result;
}
