#version 330 core

uniform sampler1D Row9;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

vec4 PS9(vec2 uv)
{
    return texture(Row9, uv.x) + textureLod(Row9, vec4(uv.x, 0, 0, 1).x, vec4(uv.x, 0, 0, 1).w) + texture(Row9, vec4(uv.x, 0, 0, -1).x, vec4(uv.x, 0, 0, -1).w) + textureProj(Row9, vec4(uv.x, 0, 0, 2)) + textureGrad(Row9, uv.x, dFdx(uv.x), dFdy(uv.x));
}

void main()
{
    vec2 fxc_uv;
    fxc_uv = v_TEXCOORD0.xy;
    vec4 fxc_result = PS9(fxc_uv);
    o_COLOR0 = fxc_result;
}
