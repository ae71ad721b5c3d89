#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler3D;
precision highp samplerCube;
precision highp sampler2DShadow;
precision highp sampler2DArray;
precision highp isampler2D;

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

int fxc_wrap(int i, int n)
{
    return i >= 0 ? i % n : n - 1 - (-1 - i) % n;
}

vec4 fxc_gather_wrap_border(sampler2D s, vec2 uv, ivec2 offset, vec4 border)
{
    ivec2 size = textureSize(s, 0);
    ivec2 t0 = ivec2(floor(uv * vec2(size) - 0.5)) + offset;
    ivec2 t1 = t0 + 1;
    int u0 = fxc_wrap(t0.x, size.x);
    int u1 = fxc_wrap(t1.x, size.x);
    int v0 = clamp(t0.y, 0, size.y - 1);
    int v1 = clamp(t1.y, 0, size.y - 1);
    return vec4(v1 == t1.y ? texelFetch(s, ivec2(u0, v1), 0).r : border.r,
        v1 == t1.y ? texelFetch(s, ivec2(u1, v1), 0).r : border.r,
        v0 == t0.y ? texelFetch(s, ivec2(u1, v0), 0).r : border.r,
        v0 == t0.y ? texelFetch(s, ivec2(u0, v0), 0).r : border.r);
}

int fxc_mirror(int i, int n)
{
    int m = fxc_wrap(i, 2 * n);
    return m < n ? m : 2 * n - 1 - m;
}

int fxc_mirror_once(int i, int n)
{
    return min(i < 0 ? -1 - i : i, n - 1);
}

vec4 fxc_gather_mirror_mirror_once(sampler2D s, vec2 uv, ivec2 offset)
{
    ivec2 size = textureSize(s, 0);
    ivec2 t0 = ivec2(floor(uv * vec2(size) - 0.5)) + offset;
    ivec2 t1 = t0 + 1;
    int u0 = fxc_mirror(t0.x, size.x);
    int u1 = fxc_mirror(t1.x, size.x);
    int v0 = fxc_mirror_once(t0.y, size.y);
    int v1 = fxc_mirror_once(t1.y, size.y);
    return vec4(texelFetch(s, ivec2(u0, v1), 0).r,
        texelFetch(s, ivec2(u1, v1), 0).r,
        texelFetch(s, ivec2(u1, v0), 0).r,
        texelFetch(s, ivec2(u0, v0), 0).r);
}

vec4 fxc_gather_clamp_clamp(sampler2DArray s, vec3 uv, ivec2 offset)
{
    ivec2 size = textureSize(s, 0).xy;
    ivec2 t0 = ivec2(floor(uv.xy * vec2(size) - 0.5)) + offset;
    ivec2 t1 = t0 + 1;
    int slice = clamp(int(roundEven(uv.z)), 0, textureSize(s, 0).z - 1);
    int u0 = clamp(t0.x, 0, size.x - 1);
    int u1 = clamp(t1.x, 0, size.x - 1);
    int v0 = clamp(t0.y, 0, size.y - 1);
    int v1 = clamp(t1.y, 0, size.y - 1);
    return vec4(texelFetch(s, ivec3(u0, v1, slice), 0).r,
        texelFetch(s, ivec3(u1, v1, slice), 0).r,
        texelFetch(s, ivec3(u1, v0, slice), 0).r,
        texelFetch(s, ivec3(u0, v0, slice), 0).r);
}

ivec4 fxc_gather_mirror_mirror_once(isampler2D s, vec2 uv, ivec2 offset)
{
    ivec2 size = textureSize(s, 0);
    ivec2 t0 = ivec2(floor(uv * vec2(size) - 0.5)) + offset;
    ivec2 t1 = t0 + 1;
    int u0 = fxc_mirror(t0.x, size.x);
    int u1 = fxc_mirror(t1.x, size.x);
    int v0 = fxc_mirror_once(t0.y, size.y);
    int v1 = fxc_mirror_once(t1.y, size.y);
    return ivec4(texelFetch(s, ivec2(u0, v1), 0).r,
        texelFetch(s, ivec2(u1, v1), 0).r,
        texelFetch(s, ivec2(u1, v0), 0).r,
        texelFetch(s, ivec2(u0, v0), 0).r);
}

vec4 PS(VSOut i)
{
    vec4 g = fxc_gather_wrap_border(Grid_WrapBorder, i.uv, ivec2(0), vec4(0.5, 0.25, 0.75, 1.0)) + fxc_gather_mirror_mirror_once(Grid_MirrorMirrorOnce, i.uv, ivec2(1, -2));
    vec4 s = fxc_gather_clamp_clamp(Slices_Defaults, vec3(i.uv, 1.5), ivec2(-1, 0));
    ivec4 n = fxc_gather_mirror_mirror_once(IntGrid_MirrorMirrorOnce, i.uv, ivec2(0));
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
