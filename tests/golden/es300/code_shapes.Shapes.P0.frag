#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler3D;
precision highp samplerCube;
precision highp sampler2DShadow;
precision highp sampler2DArray;

struct Light
{
    vec3 dir;
    vec3 color;
};

uniform mat4 M;

in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

const float Weights[3] = float[3](0.25, 0.5, 0.25);
vec3 Accum;

ivec3 fxc_idiv(ivec3 a, ivec3 b)
{
    ivec3 q = abs(a) / abs(b);
    return q * sign(a) * sign(b);
}

ivec3 fxc_ftoi(vec3 x)
{
    ivec3 i = ivec3(clamp(mix(x, vec3(0.0), isnan(x)), -2147483648.0, 2147483520.0));
    return i + ivec3(greaterThanEqual(x, vec3(2147483648.0))) * 127;
}

int fxc_idiv(int a, int b)
{
    int q = abs(a) / abs(b);
    return q * sign(a) * sign(b);
}

int fxc_imod(int a, int b)
{
    return a - b * fxc_idiv(a, b);
}

vec4 fxc_fmod(vec4 a, vec4 b)
{
    return a - b * trunc(a / b);
}

void fxc_sincos(float x, out float s, out float c)
{
    s = sin(x);
    c = cos(x);
}

vec4 fxc_lit(float n_dot_l, float n_dot_h, float m)
{
    float spec = (n_dot_l < 0.0 || n_dot_h < 0.0) ? 0.0 : pow(n_dot_h, m);
    return vec4(1.0, max(n_dot_l, 0.0), spec, 1.0);
}

void shade(Light l, vec3 n, out vec3 c, inout float count)
{
    c = vec3(clamp(dot(n, -l.dir), 0.0, 1.0)) * l.color;
    count += 1.0;
}

vec4 PS(vec2 uv, float face, vec2 vpos)
{
    ivec3 q = fxc_idiv(fxc_ftoi(vec3(uv, face) * vec3(7.0)), ivec3(2));
    int r = fxc_imod(q.x, 3);
    vec4 v = fxc_fmod(vec4(uv, -uv), vec4(0.3));
    bvec2 pick = greaterThan(uv, vec2(0.5));
    vec2 sel = mix(vec2(1.0) - uv, uv, pick);
    Light l = Light(vec3(0.0, 0.0, -1.0), vec3(1.0));
    vec3 c;
    float n = 0.0;
    shade(l, normalize(vec3(uv, 1)), c, n);
    int i = 0;
    for (; i < 3; i++)
        Accum += vec3(Weights[i]) * c;
    int i_2 = 0;
    for (; i_2 < 2; i_2++)
        n += float(i_2);
    float s;
    float co;
    fxc_sincos(uv.x, s, co);
    float k = M[0][0] + M[1][1] + M[3].w;
    switch (r)
    {
    case 0:
        k += 1.0;
        break;
    case 1:
    case 2:
        k -= 1.0;
    default:
        break;
    }
    return vec4(sel, s + co + k + n, q.y) + v + vec4(Accum, r) + fxc_lit(0.5, 0.5, 8.0) * vec4(vpos.x > 10.0);
}

void main()
{
    Accum = vec3(0.0);
    vec2 fxc_uv;
    fxc_uv = v_TEXCOORD0.xy;
    float fxc_face;
    fxc_face = (gl_FrontFacing ? 1.0 : -1.0);
    vec2 fxc_vpos;
    fxc_vpos = (gl_FragCoord.xy - vec2(0.5));
    vec4 fxc_result = PS(fxc_uv, fxc_face, fxc_vpos);
    o_COLOR0 = fxc_result;
}
