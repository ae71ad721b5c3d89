#version 330 core

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

struct V
{
    vec4 pos;
    vec2 uv;
};

in vec4 v_TEXCOORD0[];
out vec4 g_TEXCOORD0;

void fxc_Append(V v)
{
    gl_Position = v.pos;
    g_TEXCOORD0 = vec4(v.uv, 0.0, 1.0);
    gl_Position.y = -gl_Position.y;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    EmitVertex();
}

void PassThrough(V i[3])
{
    int k = 0;
    for (; k < 3; k++)
        fxc_Append(i[k]);
    EndPrimitive();
}

void main()
{
    V fxc_i[3];
    fxc_i[0].pos = gl_in[0].gl_Position;
    fxc_i[0].uv = v_TEXCOORD0[0].xy;
    fxc_i[1].pos = gl_in[1].gl_Position;
    fxc_i[1].uv = v_TEXCOORD0[1].xy;
    fxc_i[2].pos = gl_in[2].gl_Position;
    fxc_i[2].uv = v_TEXCOORD0[2].xy;
    PassThrough(fxc_i);
}
