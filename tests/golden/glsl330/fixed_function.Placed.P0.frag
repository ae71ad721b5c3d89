#version 330 core

uniform sampler2D TextureSampler;

in vec4 v_COLOR0;
in vec4 v_COLOR1;
in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
layout(location = 0) out vec4 o_COLOR0;

vec4 GlowPS(vec4 diffuse, vec4 specular, vec2 uv, vec2 detail)
{
    return texture(TextureSampler, uv) * texture(TextureSampler, detail) * diffuse + specular;
}

void main()
{
    vec4 fxc_diffuse;
    fxc_diffuse = v_COLOR0;
    vec4 fxc_specular;
    fxc_specular = v_COLOR1;
    vec2 fxc_uv;
    fxc_uv = v_TEXCOORD0.xy;
    vec2 fxc_detail;
    fxc_detail = v_TEXCOORD1.xy;
    vec4 fxc_result = GlowPS(fxc_diffuse, fxc_specular, fxc_uv, fxc_detail);
    o_COLOR0 = fxc_result;
}
