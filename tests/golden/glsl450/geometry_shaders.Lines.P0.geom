#version 450

layout(lines) in;
layout(line_strip, max_vertices = 4) out;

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

void Emit(V a, vec2 shift)
{
    a.pos.xy += shift * vec2(a.pos.w);
    fxc_Append(a);
}

void Outline(V i[2])
{
    Emit(i[0], vec2(0, 0));
    Emit(i[1], vec2(0, 0));
    EndPrimitive();
    Emit(i[0], vec2(0.01, 0));
    Emit(i[1], vec2(0.01, 0));
}

void main()
{
    V fxc_i[2];
    fxc_i[0].pos = gl_in[0].gl_Position;
    fxc_i[0].uv = v_TEXCOORD0[0].xy;
    fxc_i[1].pos = gl_in[1].gl_Position;
    fxc_i[1].uv = v_TEXCOORD0[1].xy;
    Outline(fxc_i);
}
