#version 330 core

struct VSOut
{
    vec4 pos;
    vec2 uv;
};

uniform uint Mip;
uniform sampler2D Grid;
uniform sampler2D RedGrid;
uniform isampler2D IntGrid;
uniform sampler3D Volume;
uniform sampler2DArray Layers;
uniform sampler1D Row;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

uvec2 fxc_ftou(vec2 x)
{
    uvec2 u = uvec2(mix(vec2(0.0), min(x, 4294967040.0), greaterThan(x, vec2(0.0))));
    return u + uvec2(greaterThanEqual(x, vec2(4294967296.0))) * 255u;
}

vec4 PS(VSOut i)
{
    uvec2 texel = uvec2(i.pos.xy);
    vec4 a = texelFetch(Grid, ivec2(texel), 0) + texelFetch(Grid, ivec2(texel / uvec2(2u)), int(Mip)) + texelFetch(Grid, ivec2(uvec2(i.pos.xy)), 0) + texelFetch(Grid, ivec2(fxc_ftou(i.uv * vec2(4.0))), 0);
    a += texelFetch(Row, int(texel.x), 0) + texelFetch(Row, int(1u), int(1u)) + texelFetch(Layers, ivec3(uvec3(texel, 2)), 0) + texelFetch(Layers, ivec3(uvec3(ivec3(1, 1, 0))), int(Mip));
    a += texelFetch(Volume, ivec3(uvec3(1, 2, 3)), 0) + texelFetch(Volume, ivec3(uvec3(0, 0, 0)), int(2u));
    ivec4 n = texelFetch(IntGrid, ivec2(texel), 0) + texelFetch(IntGrid, ivec2(texel), int(1u)).yxzw;
    float r = texelFetch(RedGrid, ivec2(texel), 0).x + texelFetch(Grid, ivec2(texel), 0).y + texelFetch(Grid, ivec2(texel), int(1u))[2];
    return a + vec4(n) + vec4(r);
}

void main()
{
    VSOut fxc_i;
    fxc_i.pos = vec4(gl_FragCoord.xyz, 1.0 / gl_FragCoord.w);
    fxc_i.uv = v_TEXCOORD0.xy;
    vec4 fxc_result = PS(fxc_i);
    o_COLOR0 = fxc_result;
}
