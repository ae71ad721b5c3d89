#version 330 core

struct VOut
{
    vec4 pos;
    vec2 uv;
    vec3 dir;
};

uniform sampler3D Volume;
uniform samplerCube Env;
uniform sampler2D Diffuse;

in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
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
