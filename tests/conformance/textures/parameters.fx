// Textures and samplers as function parameters, elements of resource arrays, local resources.
// HLSL resolves each texture and sampler an expression names to one declared resource when it
// compiles (parameters, locals and constant array indices included), so a function reads
// whichever texture and sampler its caller passes: Point (WRAP) and Linear (CLAMP) read the same
// 4x4 known texture differently, (0.3, 0.6) through Point is texel (1, 2), (0.25, 0.375) through
// Linear the mean (0.5, 1).  D3D10's default sampler state is MIN_MAG_MIP_LINEAR with CLAMP.
// The depth texture holds (x + 4 y + 0.5) / 16: 0.59375 at texel (1, 2), 0.96875 at (3, 3).
#include "../conformance.fxh"

Texture2D Grid;
Texture2D Other;
Texture2D Shadow;
Texture2D Layers[3];
SamplerState Samplers[2];
SamplerState Point { Filter = MIN_MAG_MIP_POINT; AddressU = WRAP; AddressV = WRAP; };
SamplerState Linear { Filter = MIN_MAG_MIP_LINEAR; AddressU = CLAMP; AddressV = CLAMP; };
SamplerComparisonState Less { Filter = COMPARISON_MIN_MAG_MIP_POINT; ComparisonFunc = LESS; };
SamplerComparisonState GreaterEqual { Filter = COMPARISON_MIN_MAG_MIP_POINT; ComparisonFunc = GREATER_EQUAL; };
static const int Two = 2;
float One = 1;
int IOne = 1;

float4 Read(Texture2D t, SamplerState s, float2 uv) { return t.Sample(s, uv); }

float4 TwoPairs() : SV_Target { return float4(Read(Grid, Point, float2(0.3, 0.6) * One).xy, Read(Other, Linear, float2(0.25, 0.375) * One).xy); }
technique TwoPairs < float4 Expected = {1, 2, 0.5, 1}; > { pass { PS4(TwoPairs); } }

// passes its parameters on; Load of mip 1 texel (1, 0) is (1, 0, 1, 1)
float4 Outer(Texture2D t, SamplerState s, float2 uv) { return Read(t, s, uv) + t.Load(int3(1, 0, 1) * IOne); }
float4 NestedCall() : SV_Target { return Outer(Grid, Point, float2(0.3, 0.6) * One); }
technique NestedCall < float4 Expected = {2, 2, 1, 2}; > { pass { PS4(NestedCall); } }

float4 LocalResources() : SV_Target { Texture2D t = Other; SamplerState s = Linear; float4 a = Read(t, s, float2(0.25, 0.375) * One); t = Grid; return float4(a.xy, t.Sample(Point, float2(0.3, 0.6) * One).xy); }
technique LocalResources < float4 Expected = {0.5, 1, 1, 2}; > { pass { PS4(LocalResources); } }

float4 ArrayElement() : SV_Target { return float4(Layers[2].Sample(Samplers[1], float2(0.25, 0.375) * One).xy, Layers[Two - 1].Sample(Point, float2(0.3, 0.6) * One).xy); }
technique ArrayElement < float4 Expected = {0.5, 1, 1, 2}; > { pass { PS4(ArrayElement); } }

float4 Element(Texture2D all[3], SamplerState s, float2 uv) { return all[1].Sample(s, uv) + all[0].Load(int3(3, 1, 0) * IOne); }
float4 ArrayParameter() : SV_Target { return Element(Layers, Point, float2(0.3, 0.6) * One); }
technique ArrayParameter < float4 Expected = {4, 3, 0, 2}; > { pass { PS4(ArrayParameter); } }

float Compare(Texture2D depth, SamplerComparisonState c, float2 uv, float ref) { return depth.SampleCmpLevelZero(c, uv, ref); }
float4 ComparisonParameter() : SV_Target { return float4(Compare(Shadow, Less, float2(0.3, 0.6) * One, 0.5), Compare(Shadow, Less, float2(0.3, 0.6) * One, 0.7),
    Compare(Shadow, GreaterEqual, float2(0.9, 0.9) * One, 0.96875), Compare(Shadow, GreaterEqual, float2(0.9, 0.9) * One, 0.9)); }
technique ComparisonParameter < float4 Expected = {1, 0, 1, 0}; > { pass { PS4(ComparisonParameter); } }

// the queries and the indexing operators on a parameter: 4x4 with 3 levels; t[(2, 1)] is
// (2, 1, 0, 1), t.mips[1][(1, 0)] is (1, 0, 1, 1)
float4 Queries(Texture2D t) { uint w, h, levels; t.GetDimensions(0, w, h, levels); return float4(w, h, levels, t[uint2(2, 1) * IOne].x + t.mips[1][uint2(1, 0) * IOne].z); }
float4 QueriesOfParameter() : SV_Target { return Queries(Grid); }
technique QueriesOfParameter < float4 Expected = {4, 4, 3, 3}; > { pass { PS4(QueriesOfParameter); } }

// a loop indexing a resource array by its counter is unrolled (Microsoft's compiler does so,
// warning X3550): texels (0, 1), (1, 1), (2, 1) of the three layers summed
float4 LoopOverArray() : SV_Target { float4 a = 0; for (int i = 0; i < 3; i++) a += Layers[i].Load(int3(i, 1, 0) * IOne); return a; }
technique LoopOverArray < float4 Expected = {3, 3, 0, 3}; > { pass { PS4(LoopOverArray); } }
