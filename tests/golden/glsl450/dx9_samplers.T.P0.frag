#version 450

struct VOut
{
    vec4 pos;
    vec2 uv;
    vec3 dir;
};

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    mat4 WorldViewProj;
};
layout(set = 0, binding = 1) uniform sampler3D Volume;
layout(set = 0, binding = 2) uniform samplerCube Env;
layout(set = 0, binding = 3) uniform sampler2D Diffuse;

layout(location = 0) in vec4 v_TEXCOORD0;
layout(location = 1) in vec4 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

void fxc_clip(float x)
{
    if (x < 0.0)
        discard;
}

vec4 PS(VOut i)
{
    vec4 c = texture(Diffuse, i.uv);
    c += textureLod(Diffuse, vec4(i.uv, 0, 2.0).xy, vec4(i.uv, 0, 2.0).w);
    c += texture(Diffuse, vec4(i.uv, 0, 1).xy, vec4(i.uv, 0, 1).w);
    c += textureProj(Diffuse, vec4(i.uv, 0, 2));
    c += textureGrad(Diffuse, i.uv, dFdx(i.uv), dFdy(i.uv));
    c += texture(Env, i.dir);
    c += texture(Volume, i.dir);
    fxc_clip(c.w - 0.1);
    return c;
}

void main()
{
    VOut fxc_i;
    fxc_i.pos = vec4(0.0);
    fxc_i.uv = v_TEXCOORD0.xy;
    fxc_i.dir = v_TEXCOORD1.xyz;
    vec4 fxc_result = PS(fxc_i);
    o_COLOR0 = fxc_result;
    if (!(o_COLOR0.a > 0.5019608))
        discard;
}
