// Direct3D 10's resource indexing operators on textures with known texels (docs/conformance.md):
// T[location] reads the texel at mip level 0 ("This method always accesses the first mip level"),
// T.mips[mip][location] one of mip level `mip`, Texture2DMS's T[location] sample 0 and
// T.sample[sample][location] one sample (Microsoft's Operator[], mips.Operator[][] and
// sample.Operator[][] pages).  Locations are uints: a float one converts as HLSL converts floats
// to uint (truncated), a signed one keeps its bits.  Each reads what Load reads; Load's page says an
// out-of-range location reads 0 ("Direct3D guarantees to return zero for any resource that is
// accessed out of bounds"), while GL's texelFetch out of range is undefined without robust buffer
// access and fxc adds no guard, so every case here reads in range.  GLSL ES 3.00 has no buffer or
// multisampled textures: fxc refuses those for es300.
#include "../conformance.fxh"

Texture2D Grid;
Texture1D Row;
Texture3D Volume;
Texture2DArray Layers;
Texture2D<int4> IntGrid;
Texture2D<float> RedGrid;
Buffer<float4> Items;
Texture2DMS<float4, 4> Multi;
uint UOne = 1;
int IOne = 1;
float One = 1;
uint Mip = 1;

float4 Index() : SV_Target { return Grid[uint2(1, 2) * UOne]; }
technique Index < float4 Expected = {1, 2, 0, 1}; > { pass { PS4(Index); } }

float4 IndexSigned() : SV_Target { return Grid[int2(3, 0) * IOne]; }
technique IndexSigned < float4 Expected = {3, 0, 0, 1}; > { pass { PS4(IndexSigned); } }

float4 IndexFloatTruncates() : SV_Target { return Grid[float2(2.75, 1.5) * One]; }
technique IndexFloatTruncates < float4 Expected = {2, 1, 0, 1}; > { pass { PS4(IndexFloatTruncates); } }

float4 IndexAtPixel(float4 pos : SV_Position) : SV_Target { return Grid[pos.xy]; }
technique IndexAtPixel < float4 Expected = {3, 1, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 1}; > { pass { PS4(IndexAtPixel); } }

// every pixel of a 4x4 target: the operators read what Load reads
float4 SameAsLoad(float4 pos : SV_Position) : SV_Target
{
    uint2 p = uint2(pos.xy);
    return float4(any(Grid[p] != Grid.Load(int3(p, 0))), any(Grid.mips[1][p / 2] != Grid.Load(int3(p / 2, 1))),
                  any(Layers[uint3(p, 2)] != Layers.Load(int4(p, 2, 0))), 1);
}
technique SameAsLoad < float4 Expected = {0, 0, 0, 1}; int2 Size = {4, 4}; > { pass { PS4(SameAsLoad); } }

float4 Mips() : SV_Target { return float4(Grid.mips[1][uint2(1, 0) * UOne].xyz, Grid.mips[2][uint2(0, 0) * UOne].z); }
technique Mips < float4 Expected = {1, 0, 1, 2}; > { pass { PS4(Mips); } }

float4 MipsOfAParameter() : SV_Target { return Grid.mips[Mip][uint2(1, 1) * UOne]; }
technique MipsOfAParameter < float4 Expected = {1, 1, 1, 1}; > { pass { PS4(MipsOfAParameter); } }

float4 Components() : SV_Target { return float4(Grid[uint2(1, 2) * UOne].yx, Grid.mips[1][uint2(1, 1) * UOne][2], Grid[uint2(3, 3) * UOne].g); }
technique Components < float4 Expected = {2, 1, 1, 3}; > { pass { PS4(Components); } }

float4 Index1D() : SV_Target { return float4(Row[2 * UOne].x, Row.mips[1][1 * UOne].xz, Row[3 * UOne].w); }
technique Index1D < float4 Expected = {2, 1, 1, 1}; > { pass { PS4(Index1D); } }

float4 Index3D() : SV_Target { return Volume[uint3(3, 1, 2) * UOne] + Volume.mips[1][uint3(1, 0, 1) * UOne] * 10; }
technique Index3D < float4 Expected = {13, 1, 12, 10}; > { pass { PS4(Index3D); } }

float4 IndexArray() : SV_Target { return Layers[uint3(2, 3, 1) * UOne] + Layers.mips[1][uint3(1, 0, 2) * UOne] * 10; }
technique IndexArray < float4 Expected = {12, 3, 21, 10}; > { pass { PS4(IndexArray); } }

float4 IndexInt() : SV_Target { int4 t = IntGrid[uint2(2, 3) * UOne]; return t * 2 + IntGrid.mips[1][uint2(1, 0) * UOne].z; }
technique IndexInt < float4 Expected = {5, 7, 1, 3}; > { pass { PS4(IndexInt); } }

float4 IndexSingleChannel() : SV_Target { float r = RedGrid[uint2(3, 2) * UOne]; return float4(r, RedGrid.mips[1][uint2(1, 1) * UOne], 0, 1); }
technique IndexSingleChannel < float4 Expected = {3, 1, 0, 1}; > { pass { PS4(IndexSingleChannel); } }

float4 IndexBuffer() : SV_Target { return Items[5 * UOne] + Items.Load(7 * IOne) * 10; }
technique IndexBuffer < string XFail_es300 = "GLSL ES 3.00 has no buffer textures (samplerBuffer is ES 3.20): fxc refuses them";
    float4 Expected = {75, 0, 0, 11}; > { pass { PS4(IndexBuffer); } }

// Texture2DMS: T[location] is sample 0; sample s of texel (x, y) holds (x, y, s, 1)
float4 IndexMultisampled() : SV_Target { return Multi[uint2(2, 1) * UOne] + Multi.sample[3][uint2(1, 2) * UOne] * 10; }
technique IndexMultisampled < string XFail_es300 = "GLSL ES 3.00 has no multisampled textures (sampler2DMS is ES 3.10): fxc refuses them";
    float4 Expected = {12, 21, 30, 11}; > { pass { PS4(IndexMultisampled); } }

float4 LoadMultisampled() : SV_Target { return Multi.Load(int2(3, 0) * IOne, 2) + Multi.Load(int2(1, 1) * IOne, 1, int2(1, -1)) * 10; }
technique LoadMultisampled < string XFail_es300 = "GLSL ES 3.00 has no multisampled textures (sampler2DMS is ES 3.10): fxc refuses them";
    float4 Expected = {23, 0, 12, 11}; > { pass { PS4(LoadMultisampled); } }
