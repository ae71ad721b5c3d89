#version 450

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    mat4 M;
    mat3x4 Bones[2];
};

layout(location = 0) in vec4 a_POSITION0;
layout(location = 1) in ivec4 a_BLENDINDICES0;
layout(location = 2) in vec2 a_TEXCOORD0;
layout(location = 0) out vec4 v_TEXCOORD0;

vec4 VS(vec4 p, ivec4 idx, inout vec2 uv)
{
    vec3 skinned = (p * Bones[idx.x]) + (p * Bones[idx.y]);
    return (M * vec4(skinned, 1));
}

void main()
{
    vec4 fxc_p;
    fxc_p = a_POSITION0;
    ivec4 fxc_idx;
    fxc_idx = a_BLENDINDICES0;
    vec2 fxc_uv;
    fxc_uv = a_TEXCOORD0;
    vec4 fxc_result = VS(fxc_p, fxc_idx, fxc_uv);
    v_TEXCOORD0 = vec4(fxc_uv, 0.0, 1.0);
    gl_Position = fxc_result;
    gl_Position.y = -gl_Position.y;
}
