#version 450

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    mat4 u_fxc1_ff1_world;
    mat4 u_fxc1_ff1_view;
};
layout(set = 0, binding = 1) uniform sampler2D TextureSampler;

layout(location = 0) in vec4 v_COLOR0;
layout(location = 1) in vec4 v_COLOR1;
layout(location = 2) in vec4 v_TEXCOORD0;
layout(location = 3) in vec4 v_TEXCOORD1;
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
