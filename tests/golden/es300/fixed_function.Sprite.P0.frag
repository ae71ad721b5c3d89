#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler3D;
precision highp samplerCube;
precision highp sampler2DShadow;
precision highp sampler2DArray;

uniform sampler2D TextureSampler;

in vec4 v_COLOR0;
in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

vec4 SpritePS(vec4 color, vec2 uv)
{
    return texture(TextureSampler, uv) * color;
}

void main()
{
    vec4 fxc_color;
    fxc_color = v_COLOR0;
    vec2 fxc_uv;
    fxc_uv = v_TEXCOORD0.xy;
    vec4 fxc_result = SpritePS(fxc_color, fxc_uv);
    o_COLOR0 = fxc_result;
}
