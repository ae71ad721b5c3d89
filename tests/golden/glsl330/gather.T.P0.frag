#version 330 core
#extension GL_ARB_texture_gather : require

struct VSOut
{
    vec4 pos;
    vec2 uv;
};

uniform isampler2D IntGrid_MirrorMirrorOnce;
uniform sampler2DArray Slices_Defaults;
uniform sampler2D Grid_MirrorMirrorOnce;
uniform sampler2D Grid_WrapBorder;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

vec4 PS(VSOut i)
{
    vec4 g = textureGather(Grid_WrapBorder, i.uv) + textureGatherOffset(Grid_MirrorMirrorOnce, i.uv, ivec2(1, -2));
    vec4 s = textureGatherOffset(Slices_Defaults, vec3(i.uv, 1.5), ivec2(-1, 0));
    ivec4 n = textureGather(IntGrid_MirrorMirrorOnce, i.uv);
    return g + s + vec4(n);
}

void main()
{
    VSOut fxc_i;
    fxc_i.pos = vec4(gl_FragCoord.xyz, 1.0 / gl_FragCoord.w);
    fxc_i.uv = v_TEXCOORD0.xy;
    vec4 fxc_result = PS(fxc_i);
    o_COLOR0 = fxc_result;
}
