// The GLSL name fxc makes up for a (texture, SamplerState) pair, Grid_Point, is also a name of
// the effect: a parameter, or a local of the shader that samples.  Both keep their own values
// (HLSL knows no such pair name).  Texels as in dx9.fx: Grid at (0.3, 0.6) is (1, 2, 0, 1).
#include "../conformance.fxh"

Texture2D Grid;
SamplerState Point { Filter = MIN_MAG_MIP_POINT; AddressU = WRAP; AddressV = WRAP; };
SamplerState Linear { Filter = MIN_MAG_MIP_POINT; AddressU = CLAMP; AddressV = CLAMP; };
float4 Grid_Point = {10, 20, 30, 40};
float One = 1;

float4 PairNamedLikeAParameter() : SV_Target { return Grid.Sample(Point, float2(0.3, 0.6) * One) + Grid_Point; }
technique PairNamedLikeAParameter < float4 Expected = {11, 22, 30, 41}; > { pass { PS4(PairNamedLikeAParameter); } }

float4 PairNamedLikeALocal() : SV_Target
{
    float4 Grid_Linear = 100 * One;
    return Grid.Sample(Linear, float2(0.3, 0.6) * One) + Grid_Linear;
}
technique PairNamedLikeALocal < float4 Expected = {101, 102, 100, 101}; > { pass { PS4(PairNamedLikeALocal); } }
