#version 450

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
layout(location = 0) out vec4 v_TEXCOORD0;

void VS(vec4 p, out vec4 o, inout vec2 uv)
{
    o = p;
}

void main()
{
    vec4 fxc_p;
    fxc_p = a_POSITION0;
    vec4 fxc_o;
    vec2 fxc_uv;
    fxc_uv = a_TEXCOORD0;
    VS(fxc_p, fxc_o, fxc_uv);
    gl_Position = fxc_o;
    v_TEXCOORD0 = vec4(fxc_uv, 0.0, 1.0);
    gl_Position.y = -gl_Position.y;
}
