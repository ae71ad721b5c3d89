#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler3D;
precision highp samplerCube;
precision highp sampler2DShadow;
precision highp sampler2DArray;

struct Acc
{
    float sum;
    int count;
};

uniform float Gain;

layout(location = 0) out vec4 o_COLOR0;

float n;
float fxc_1_n;
float fxc_2_n;
float fxc_3_n[3];
Acc fxc_4_acc;
int fxc_5_fromConst;

float Scaled()
{
    int k = 2;
    fxc_3_n[1] += fxc_2_n;
    fxc_4_acc.sum += fxc_3_n[1];
    fxc_4_acc.count += fxc_5_fromConst;
    return fxc_4_acc.sum + float(fxc_4_acc.count) + fxc_2_n;
}

float Tick()
{
    fxc_1_n += 1.0;
    return fxc_1_n;
}

vec4 PS()
{
    float half_ = 0.5;
    return vec4(Tick(), Tick(), Scaled(), n) * vec4(half_);
}

void main()
{
    n = 100.0;
    fxc_1_n = 0.0;
    fxc_3_n = float[3](0.0, 0.0, 0.0);
    fxc_4_acc = Acc(0.0, 0);
    fxc_5_fromConst = 8;
    fxc_2_n = Gain * 3.0;
    vec4 fxc_result = PS();
    o_COLOR0 = fxc_result;
}
