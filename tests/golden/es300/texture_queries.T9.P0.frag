#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler3D;
precision highp samplerCube;
precision highp sampler2DShadow;
precision highp sampler2DArray;

uniform sampler2D Row9;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

vec4 PS9(vec2 uv)
{
    return texture(Row9, vec2(uv.x, 0.5)) + textureLod(Row9, vec2(vec4(uv.x, 0, 0, 1).x, 0.5), vec4(uv.x, 0, 0, 1).w) + texture(Row9, vec2(vec4(uv.x, 0, 0, -1).x, 0.5), vec4(uv.x, 0, 0, -1).w) + texture(Row9, vec2(vec4(uv.x, 0, 0, 2).x / vec4(uv.x, 0, 0, 2).w, 0.5)) + textureGrad(Row9, vec2(uv.x, 0.5), vec2(dFdx(uv.x), 0.0), vec2(dFdy(uv.x), 0.0));
}

void main()
{
    vec2 fxc_uv;
    fxc_uv = v_TEXCOORD0.xy;
    vec4 fxc_result = PS9(fxc_uv);
    o_COLOR0 = fxc_result;
}
