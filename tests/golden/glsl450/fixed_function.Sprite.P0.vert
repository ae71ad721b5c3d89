#version 450

struct u_fxc1_ff1_out
{
    vec4 position;
    vec4 COLOR0;
    vec4 TEXCOORD0;
};

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    mat4 u_fxc1_ff1_world;
    mat4 u_fxc1_ff1_view;
    mat4 u_fxc1_ff1_projection;
};

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec4 a_COLOR0;
layout(location = 2) in vec4 a_TEXCOORD0;
layout(location = 0) out vec4 v_COLOR0;
layout(location = 1) out vec4 v_TEXCOORD0;

u_fxc1_ff1_out u_fxc1_ff1_vs(vec4 position, vec4 COLOR0, vec4 TEXCOORD0)
{
    u_fxc1_ff1_out o;
    o.position = (u_fxc1_ff1_projection * (u_fxc1_ff1_view * (u_fxc1_ff1_world * position)));
    o.COLOR0 = COLOR0;
    o.TEXCOORD0 = TEXCOORD0;
    return o;
}

void main()
{
    vec4 fxc_position;
    fxc_position = a_POSITION0;
    vec4 fxc_COLOR0;
    fxc_COLOR0 = a_COLOR0;
    vec4 fxc_TEXCOORD0;
    fxc_TEXCOORD0 = a_TEXCOORD0;
    u_fxc1_ff1_out fxc_result = u_fxc1_ff1_vs(fxc_position, fxc_COLOR0, fxc_TEXCOORD0);
    gl_Position = fxc_result.position;
    v_COLOR0 = fxc_result.COLOR0;
    v_TEXCOORD0 = fxc_result.TEXCOORD0;
    gl_Position.y = -gl_Position.y;
}
