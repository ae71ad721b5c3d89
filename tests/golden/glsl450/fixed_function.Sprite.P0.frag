#version 450

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    mat4 u_fxc1_ff1_world;
    mat4 u_fxc1_ff1_view;
    mat4 u_fxc1_ff1_projection;
};
layout(set = 0, binding = 1) uniform sampler2D TextureSampler;

layout(location = 0) in vec4 v_COLOR0;
layout(location = 1) in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

vec4 SpritePS(vec4 color, vec2 uv)
{
    return texture(TextureSampler, uv) * color;
}

void main()
{
    vec4 fxc_color;
    fxc_color = v_COLOR0;
    vec2 fxc_uv;
    fxc_uv = v_TEXCOORD0.xy;
    vec4 fxc_result = SpritePS(fxc_color, fxc_uv);
    o_COLOR0 = fxc_result;
}
