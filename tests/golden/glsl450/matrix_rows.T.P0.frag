#version 450

layout(std140, set = 0, binding = 0) uniform fxc_Parameters
{
    ivec2[3] Counts;
    mat2 Weights;
};

layout(location = 0) in vec4 v_TEXCOORD0;
layout(location = 0) out vec4 o_COLOR0;

ivec2[3] fxc_sub(ivec2[3] p0, ivec2[3] p1)
{
    return ivec2[3](p0[0] - p1[0], p0[1] - p1[1], p0[2] - p1[2]);
}

ivec2[3] fxc_mul(ivec2[3] p0, ivec2[3] p1)
{
    return ivec2[3](p0[0] * p1[0], p0[1] * p1[1], p0[2] * p1[2]);
}

ivec2 fxc_idiv(ivec2 a, ivec2 b)
{
    ivec2 q = abs(a) / abs(b);
    return q * sign(a) * sign(b);
}

ivec2[2] fxc_div(ivec2[2] p0, ivec2[2] p1)
{
    return ivec2[2](fxc_idiv(p0[0], p1[0]), fxc_idiv(p0[1], p1[1]));
}

ivec2[2] fxc_to_int2x2(ivec2[3] p0)
{
    return ivec2[2](p0[0], p0[1]);
}

bvec2[2] fxc_gt(mat2 p0, mat2 p1)
{
    return bvec2[2](greaterThan(p0[0], p1[0]), greaterThan(p0[1], p1[1]));
}

mat2 fxc_select(bvec2[2] p0, mat2 p1, mat2 p2)
{
    return mat2(mix(p2[0], p1[0], p0[0]), mix(p2[1], p1[1], p0[1]));
}

vec2 fxc_set_m00_m11(inout mat2 m, vec2 v)
{
    m[0][0] = v.x;
    m[1][1] = v.y;
    return v;
}

ivec2 fxc_matmul(ivec3 p0, ivec2[3] p1)
{
    return p0.x * p1[0] + p0.y * p1[1] + p0.z * p1[2];
}

bvec2[2] fxc_not(bvec2[2] p0)
{
    return bvec2[2](not(p0[0]), not(p0[1]));
}

void Bump(inout vec2 r)
{
    r += vec2(1.0);
}

vec4 PS(vec2 uv)
{
    ivec2[3] c = fxc_sub(fxc_mul(Counts, ivec2[3](ivec2(2), ivec2(2), ivec2(2))), ivec2[3](ivec2(uv.x, 0), ivec2(1, 1), ivec2(2, uv.y)));
    ivec2[2] q = fxc_div(fxc_to_int2x2(c), ivec2[2](ivec2(3), ivec2(3)));
    bvec2[2] big = fxc_gt(Weights, mat2(2.0, 2.0, 2.0, 2.0));
    mat2 w = fxc_select(big, Weights, -Weights);
    fxc_set_m00_m11(w, vec2(w[0][0], w[1][1]) + vec2(q[0].x, q[1].y));
    vec2 fxc_arg1 = vec2(w[0][1], w[1][0]);
    Bump(fxc_arg1);
    w[0][1] = fxc_arg1.x;
    w[1][0] = fxc_arg1.y;
    ivec2 v = fxc_matmul(ivec3(1, 2, 3), c);
    return vec4(w[0] + w[1], v) + vec4(any(bvec2(fxc_not(big)[0])) || any(bvec2(fxc_not(big)[1])));
}

void main()
{
    vec2 fxc_uv;
    fxc_uv = v_TEXCOORD0.xy;
    vec4 fxc_result = PS(fxc_uv);
    o_COLOR0 = fxc_result;
}
