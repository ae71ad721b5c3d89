// Filters: D3D9 MinFilter / MagFilter / MipFilter, MaxMipLevel and MipMapLodBias; D3D10 Filter
// values.  Texels as in dx9.fx (2D (x, y, L, 1), 4x4 / 2x2 / 1x1).  Microsoft, D3DSAMP_MAXMIPLEVEL:
// "level-of-detail index of largest map to use ... 0 (which represents the largest map)";
// D3DSAMP_MIPMAPLODBIAS: "Mipmap level-of-detail bias"; MipFilter NONE: mipmapping disabled (level 0).
#include "../conformance.fxh"

texture Grid;
sampler2D PointNoMip = sampler_state { Texture = <Grid>; MinFilter = Point; MagFilter = Point; MipFilter = None; };
sampler2D LinearNoMip = sampler_state { Texture = <Grid>; MinFilter = Linear; MagFilter = Linear; MipFilter = None; };
sampler2D PointMipPoint = sampler_state { Texture = <Grid>; MinFilter = Point; MagFilter = Point; MipFilter = Point; };
sampler2D PointMipLinear = sampler_state { Texture = <Grid>; MinFilter = Point; MagFilter = Point; MipFilter = Linear; };
sampler2D MinPointMagLinear = sampler_state { Texture = <Grid>; MinFilter = Point; MagFilter = Linear; MipFilter = Point; };
sampler2D MinLinearMagPoint = sampler_state { Texture = <Grid>; MinFilter = Linear; MagFilter = Point; MipFilter = Point; };
sampler2D MaxMip1 = sampler_state { Texture = <Grid>; MinFilter = Point; MagFilter = Point; MipFilter = Point; MaxMipLevel = 1; };
sampler2D Bias1 = sampler_state { Texture = <Grid>; MinFilter = Point; MagFilter = Point; MipFilter = Point; MipMapLodBias = 1.0; };
sampler2D AnisotropicSampler = sampler_state { Texture = <Grid>; MinFilter = Anisotropic; MagFilter = Linear; MipFilter = Point; MaxAnisotropy = 1; };
Texture2D Grid10;
SamplerState MinMagMipPoint { Filter = MIN_MAG_MIP_POINT; };
SamplerState MinMagLinearMipPoint { Filter = MIN_MAG_LINEAR_MIP_POINT; };
SamplerState MinMagMipLinear { Filter = MIN_MAG_MIP_LINEAR; };
SamplerState MinPointMagLinearMipPoint { Filter = MIN_POINT_MAG_LINEAR_MIP_POINT; };
SamplerState MinLinearMagMipPoint { Filter = MIN_LINEAR_MAG_MIP_POINT; };
SamplerState MinMagPointMipLinear { Filter = MIN_MAG_POINT_MIP_LINEAR; };
SamplerState DefaultState { };
SamplerState PointBias1 { Filter = MIN_MAG_MIP_POINT; MipLODBias = 1; };
SamplerState MinLod1 { Filter = MIN_MAG_MIP_POINT; MinLOD = 1; };
SamplerState MaxLod0 { Filter = MIN_MAG_MIP_POINT; MaxLOD = 0; };
float One = 1;

// magnification: a constant coordinate (zero derivatives)
float4 MagPoint() : COLOR { return tex2D(PointNoMip, float2(0.4375, 0.625) * One); }
technique MagPoint < float4 Expected = {1, 2, 0, 1}; > { pass { PS3(MagPoint); } }

float4 MagLinear() : COLOR { return tex2D(LinearNoMip, float2(0.4375, 0.625) * One); }
technique MagLinear < float4 Expected = {1.25, 2, 0, 1}; > { pass { PS3(MagLinear); } }

float4 MagLinearMinPoint() : COLOR { return tex2D(MinPointMagLinear, float2(0.4375, 0.625) * One); }
technique MagLinearMinPoint < float4 Expected = {1.25, 2, 0, 1}; > { pass { PS3(MagLinearMinPoint); } }

float4 MagPointMinLinear() : COLOR { return tex2D(MinLinearMagPoint, float2(0.4375, 0.625) * One); }
technique MagPointMinLinear < float4 Expected = {1, 2, 0, 1}; > { pass { PS3(MagPointMinLinear); } }

// minification of the whole 4x4 texture into 1x1 (LOD 2) or 2x2 (LOD 1)
float4 Minify(float2 uv : TEXCOORD0) : COLOR { return tex2D(PointNoMip, uv); }
technique MinPointMipNone < float4 Expected = {2, 2, 0, 1}; > { pass { PS3(Minify); } }

float4 MinifyLinear(float2 uv : TEXCOORD0) : COLOR { return tex2D(LinearNoMip, uv); }
technique MinLinearMipNone < float4 Expected = {1.5, 1.5, 0, 1}; > { pass { PS3(MinifyLinear); } }

float4 MinifyMipPoint(float2 uv : TEXCOORD0) : COLOR { return tex2D(PointMipPoint, uv); }
technique MinPointMipPoint < float4 Expected = {0, 0, 2, 1}; > { pass { PS3(MinifyMipPoint); } }
technique MinPointMipPointLevel1 < float4 Expected = {1, 1, 1, 1}; int2 Size = {2, 2}; int2 Pixel = {1, 1}; > { pass { PS3(MinifyMipPoint); } }

float4 MinifyMinLinear(float2 uv : TEXCOORD0) : COLOR { return tex2D(MinLinearMagPoint, uv + 0.125); }
technique MinLinearMipPoint < float4 Expected = {0.25, 0.25, 1, 1}; int2 Size = {2, 2}; int2 Pixel = {0, 0}; > { pass { PS3(MinifyMinLinear); } }

float4 MipLinearBetweenLevels() : COLOR { return tex2Dlod(PointMipLinear, float4(0.5, 0.5, 0, 1.5) * One); }
technique MipLinearBetweenLevels < float4 Expected = {0.5, 0.5, 1.5, 1}; float Tolerance = 0.01; > { pass { PS3(MipLinearBetweenLevels); } }

float4 MipPointRoundsLevel() : COLOR { return tex2Dlod(PointMipPoint, float4(0.5, 0.5, 0, 1.25) * One); }
technique MipPointRoundsLevel < float4 Expected = {1, 1, 1, 1}; > { pass { PS3(MipPointRoundsLevel); } }

float4 MipNoneUsesLevel0() : COLOR { return tex2Dlod(PointNoMip, float4(0.3, 0.6, 0, 2) * One); }
technique MipNoneUsesLevel0 < float4 Expected = {1, 2, 0, 1}; > { pass { PS3(MipNoneUsesLevel0); } }

float4 MaxMipLevelClamps(float2 uv : TEXCOORD0) : COLOR { return tex2D(MaxMip1, uv); }
technique MaxMipLevelClamps < float4 Expected = {1, 0, 1, 1}; int2 Size = {4, 4}; int2 Pixel = {2, 1}; > { pass { PS3(MaxMipLevelClamps); } }

float4 LodBiasState(float2 uv : TEXCOORD0) : COLOR { return tex2D(Bias1, uv); }
technique LodBiasState < float4 Expected = {1, 1, 1, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 2}; >
{ pass { PS3(LodBiasState); } }

float4 LodBiasStateWithGradients(float2 uv : TEXCOORD0) : COLOR { return tex2Dgrad(Bias1, uv, ddx(uv), ddy(uv)); }
technique LodBiasStateWithGradients < float4 Expected = {1, 1, 1, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 2}; >
{ pass { PS3(LodBiasStateWithGradients); } }

// MipLODBias: "offset from the calculated mipmap level" (D3D10_SAMPLER_DESC), added to SampleBias's
// own bias; on a 4x4 target the 4x4 texture is read at LOD 0 before the biases, and at LOD 1 with
// SampleGrad's gradients of half the texture (OpenGL ES has no sampler bias: fxc writes it into the
// call, as a bias argument, added to the bias or LOD, or as gradients scaled by 2^bias)
float4 MipLodBiasState(float2 uv : TEXCOORD0) : SV_Target { return Grid10.Sample(PointBias1, uv); }
technique MipLodBiasState < float4 Expected = {1, 1, 1, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 2}; > { pass { PS4(MipLodBiasState); } }

float4 MipLodBiasAndSampleBias(float2 uv : TEXCOORD0) : SV_Target { return Grid10.SampleBias(PointBias1, uv, 1); }
technique MipLodBiasAndSampleBias < float4 Expected = {0, 0, 2, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 2}; > { pass { PS4(MipLodBiasAndSampleBias); } }

float4 MipLodBiasAndGradients(float2 uv : TEXCOORD0) : SV_Target { return Grid10.SampleGrad(PointBias1, uv, float2(0.5, 0), float2(0, 0.5)); }
technique MipLodBiasAndGradients < float4 Expected = {0, 0, 2, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 2}; > { pass { PS4(MipLodBiasAndGradients); } }

float4 AnisotropicMagnifiesLinearly() : COLOR { return tex2D(AnisotropicSampler, float2(0.4375, 0.625) * One); }
technique AnisotropicMagnifiesLinearly < float4 Expected = {1.25, 2, 0, 1}; > { pass { PS3(AnisotropicMagnifiesLinearly); } }

// D3D10 Filter values
float4 SampleMinMagMipPoint() : SV_Target { return Grid10.Sample(MinMagMipPoint, float2(0.4375, 0.625) * One); }
technique SampleMinMagMipPoint < float4 Expected = {1, 2, 0, 1}; > { pass { PS4(SampleMinMagMipPoint); } }

float4 SampleMinMagLinearMipPoint() : SV_Target { return Grid10.Sample(MinMagLinearMipPoint, float2(0.4375, 0.625) * One); }
technique SampleMinMagLinearMipPoint < float4 Expected = {1.25, 2, 0, 1}; > { pass { PS4(SampleMinMagLinearMipPoint); } }

float4 SampleMinPointMagLinear() : SV_Target { return Grid10.Sample(MinPointMagLinearMipPoint, float2(0.4375, 0.625) * One); }
technique SampleMinPointMagLinear < float4 Expected = {1.25, 2, 0, 1}; > { pass { PS4(SampleMinPointMagLinear); } }

float4 SampleMinLinearMagPoint() : SV_Target { return Grid10.Sample(MinLinearMagMipPoint, float2(0.4375, 0.625) * One); }
technique SampleMinLinearMagPoint < float4 Expected = {1, 2, 0, 1}; > { pass { PS4(SampleMinLinearMagPoint); } }

float4 SampleMipLinear() : SV_Target { return Grid10.SampleLevel(MinMagMipLinear, float2(0.5, 0.5) * One, 0.5); }
technique SampleMipLinear < float4 Expected = {1, 1, 0.5, 1}; float Tolerance = 0.01; > { pass { PS4(SampleMipLinear); } }

float4 SampleMipLinearPointFilters() : SV_Target { return Grid10.SampleLevel(MinMagPointMipLinear, float2(0.5, 0.5) * One, 1.5); }
technique SampleMipLinearPointFilters < float4 Expected = {0.5, 0.5, 1.5, 1}; float Tolerance = 0.01; > { pass { PS4(SampleMipLinearPointFilters); } }

float4 SampleMipPointMinify(float4 pos : SV_Position, float2 uv : TEXCOORD0) : SV_Target { return Grid10.Sample(MinMagMipPoint, uv); }
technique SampleMipPointMinify < float4 Expected = {1, 0, 1, 1}; int2 Size = {2, 2}; int2 Pixel = {1, 0}; > { pass { PS4(SampleMipPointMinify); } }

float4 SampleDefaultState() : SV_Target { return Grid10.Sample(DefaultState, float2(0.4375, 1.5) * One); }
technique SampleDefaultState < float4 Expected = {1.25, 3, 0, 1}; string Doc = "D3D10 sampler defaults: MIN_MAG_MIP_LINEAR, CLAMP"; > { pass { PS4(SampleDefaultState); } }

float4 SampleMinLod(float4 pos : SV_Position, float2 uv : TEXCOORD0) : SV_Target { return Grid10.Sample(MinLod1, uv); }
technique SampleMinLod < float4 Expected = {1, 1, 1, 1}; int2 Size = {4, 4}; int2 Pixel = {2, 3}; > { pass { PS4(SampleMinLod); } }

float4 SampleMaxLod(float4 pos : SV_Position, float2 uv : TEXCOORD0) : SV_Target { return Grid10.Sample(MaxLod0, uv); }
technique SampleMaxLod < float4 Expected = {2, 2, 0, 1}; > { pass { PS4(SampleMaxLod); } }
