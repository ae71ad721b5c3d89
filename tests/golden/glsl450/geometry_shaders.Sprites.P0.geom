#version 450

layout(points) in;
layout(triangle_strip, max_vertices = 4) out;

struct V
{
    vec4 pos;
    vec2 uv;
};

struct F
{
    vec4 pos;
    vec2 uv;
    int id;
};

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    mat4 WorldViewProjection;
    float Size;
};

layout(location = 0) in vec4 v_TEXCOORD0[];
layout(location = 0) out vec4 g_TEXCOORD0;
layout(location = 1) flat out ivec4 g_TEXCOORD1;

void fxc_Append(F v)
{
    gl_Position = v.pos;
    g_TEXCOORD0 = vec4(v.uv, 0.0, 1.0);
    g_TEXCOORD1 = ivec4(v.id, 0, 0, 1);
    gl_Position.y = -gl_Position.y;
    EmitVertex();
}

void Sprite(V i[1], uint prim)
{
    vec2 corners[4] = vec2[4](vec2(-1.0, 1.0), vec2(1.0), vec2(-1.0), vec2(1.0, -1.0));
    int k = 0;
    for (; k < 4; k++)
    {
        F f;
        f.pos = i[0].pos + vec4(corners[k] * vec2(Size), 0, 0);
        f.uv = corners[k] * vec2(0.5) + vec2(0.5);
        f.id = int(prim);
        fxc_Append(f);
    }
}

void main()
{
    V fxc_i[1];
    fxc_i[0].pos = gl_in[0].gl_Position;
    fxc_i[0].uv = v_TEXCOORD0[0].xy;
    uint fxc_prim;
    fxc_prim = uint(gl_PrimitiveIDIn);
    Sprite(fxc_i, fxc_prim);
}
