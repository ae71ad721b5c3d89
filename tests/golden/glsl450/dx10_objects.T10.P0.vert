#version 450

struct VSOut
{
    vec4 pos;
    vec2 uv;
    uint id;
};

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    mat4 ViewProj;
    float Time;
};

layout(location = 0) in vec3 a_POSITION0;
layout(location = 1) in vec2 a_TEXCOORD0;
layout(location = 0) out vec4 v_TEXCOORD0;
layout(location = 1) flat out uvec4 v_TEXCOORD1;

VSOut VS(vec3 p, vec2 uv, uint vid)
{
    VSOut o;
    o.pos = (ViewProj * vec4(p, 1));
    o.uv = uv;
    o.id = vid;
    return o;
}

void main()
{
    vec3 fxc_p;
    fxc_p = a_POSITION0;
    vec2 fxc_uv;
    fxc_uv = a_TEXCOORD0;
    uint fxc_vid;
    fxc_vid = uint(gl_VertexIndex);
    VSOut fxc_result = VS(fxc_p, fxc_uv, fxc_vid);
    gl_Position = fxc_result.pos;
    v_TEXCOORD0 = vec4(fxc_result.uv, 0.0, 1.0);
    v_TEXCOORD1 = uvec4(fxc_result.id, 0u, 0u, 1u);
    gl_Position.y = -gl_Position.y;
}
