#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler3D;
precision highp samplerCube;
precision highp sampler2DShadow;
precision highp sampler2DArray;

uniform float u_fxc1_11_n;

layout(location = 0) in vec4 a_POSITION0;

float fxc_1_n;

float Tick()
{
    fxc_1_n += 1.0;
    return fxc_1_n;
}

vec4 VS(vec4 p)
{
    return p * vec4(Tick()) + vec4(u_fxc1_11_n);
}

void main()
{
    fxc_1_n = 0.0;
    vec4 fxc_p;
    fxc_p = a_POSITION0;
    vec4 fxc_result = VS(fxc_p);
    gl_Position = fxc_result;
    gl_Position.y = -gl_Position.y;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
}
