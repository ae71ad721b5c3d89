#version 330 core

struct F
{
    vec4 pos;
    vec2 uv;
    int id;
};

in vec4 g_TEXCOORD0;
flat in ivec4 g_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

vec4 SpritePS(F f)
{
    return vec4(f.uv, f.id, 1);
}

void main()
{
    F fxc_f;
    fxc_f.pos = vec4(gl_FragCoord.xyz, 1.0 / gl_FragCoord.w);
    fxc_f.uv = g_TEXCOORD0.xy;
    fxc_f.id = g_TEXCOORD1.x;
    vec4 fxc_result = SpritePS(fxc_f);
    o_COLOR0 = fxc_result;
}
