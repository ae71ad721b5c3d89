#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler3D;
precision highp samplerCube;
precision highp sampler2DShadow;
precision highp sampler2DArray;

struct u_fxc1_ff1_out
{
    vec4 position;
    vec4 COLOR0;
    vec4 COLOR1;
    vec4 TEXCOORD0;
    vec4 TEXCOORD1;
};

uniform mat4 u_fxc1_ff1_world;
uniform mat4 u_fxc1_ff1_view;

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in vec4 a_COLOR0;
layout(location = 2) in vec4 a_COLOR1;
layout(location = 3) in vec4 a_TEXCOORD0;
layout(location = 4) in vec4 a_TEXCOORD1;
out vec4 v_COLOR0;
out vec4 v_COLOR1;
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;

const mat4 u_fxc1_ff1_projection = mat4(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.5, 1.0);

u_fxc1_ff1_out u_fxc1_ff1_vs(vec4 position, vec4 COLOR0, vec4 COLOR1, vec4 TEXCOORD0, vec4 TEXCOORD1)
{
    u_fxc1_ff1_out o;
    o.position = (u_fxc1_ff1_projection * (u_fxc1_ff1_view * (u_fxc1_ff1_world * position)));
    o.COLOR0 = COLOR0;
    o.COLOR1 = COLOR1;
    o.TEXCOORD0 = TEXCOORD0;
    o.TEXCOORD1 = TEXCOORD1;
    return o;
}

void main()
{
    vec4 fxc_position;
    fxc_position = a_POSITION0;
    vec4 fxc_COLOR0;
    fxc_COLOR0 = a_COLOR0;
    vec4 fxc_COLOR1;
    fxc_COLOR1 = a_COLOR1;
    vec4 fxc_TEXCOORD0;
    fxc_TEXCOORD0 = a_TEXCOORD0;
    vec4 fxc_TEXCOORD1;
    fxc_TEXCOORD1 = a_TEXCOORD1;
    u_fxc1_ff1_out fxc_result = u_fxc1_ff1_vs(fxc_position, fxc_COLOR0, fxc_COLOR1, fxc_TEXCOORD0, fxc_TEXCOORD1);
    gl_Position = fxc_result.position;
    v_COLOR0 = fxc_result.COLOR0;
    v_COLOR1 = fxc_result.COLOR1;
    v_TEXCOORD0 = fxc_result.TEXCOORD0;
    v_TEXCOORD1 = fxc_result.TEXCOORD1;
    gl_Position.y = -gl_Position.y;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
}
