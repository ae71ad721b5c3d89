#version 450

layout(triangles_adjacency) in;
layout(points, max_vertices = 3) out;

struct V
{
    vec4 pos;
    vec2 uv;
};

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    mat4 WorldViewProjection;
};

layout(location = 0) in vec4 v_TEXCOORD0[];
layout(location = 0) out vec4 g_TEXCOORD0;

void fxc_Append(V v)
{
    gl_Position = v.pos;
    g_TEXCOORD0 = vec4(v.uv, 0.0, 1.0);
    gl_Position.y = -gl_Position.y;
    EmitVertex();
}

void Adjacent(V i[6])
{
    fxc_Append(i[1]);
    fxc_Append(i[3]);
    fxc_Append(i[5]);
}

void main()
{
    V fxc_i[6];
    fxc_i[0].pos = gl_in[0].gl_Position;
    fxc_i[0].uv = v_TEXCOORD0[0].xy;
    fxc_i[1].pos = gl_in[1].gl_Position;
    fxc_i[1].uv = v_TEXCOORD0[1].xy;
    fxc_i[2].pos = gl_in[2].gl_Position;
    fxc_i[2].uv = v_TEXCOORD0[2].xy;
    fxc_i[3].pos = gl_in[3].gl_Position;
    fxc_i[3].uv = v_TEXCOORD0[3].xy;
    fxc_i[4].pos = gl_in[4].gl_Position;
    fxc_i[4].uv = v_TEXCOORD0[4].xy;
    fxc_i[5].pos = gl_in[5].gl_Position;
    fxc_i[5].uv = v_TEXCOORD0[5].xy;
    Adjacent(fxc_i);
}
