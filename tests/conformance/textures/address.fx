// Address modes, point-sampled outside [0, 1] on the 4x4 level (texel (x, y) = (x, y, 0, 1)):
// WRAP repeats, MIRROR reflects at every integer, CLAMP repeats the edge texel, BORDER returns the
// border colour, MIRRORONCE mirrors once about 0 and then clamps (Microsoft, D3DTEXTUREADDRESS /
// D3D10_TEXTURE_ADDRESS_MODE).  BorderColor is a D3DCOLOR (0xAARRGGBB) or a float4.
#include "../conformance.fxh"

texture Grid;
sampler2D WrapSampler = sampler_state { Texture = <Grid>; AddressU = Wrap; AddressV = Wrap; };
sampler2D MirrorSampler = sampler_state { Texture = <Grid>; AddressU = Mirror; AddressV = Mirror; };
sampler2D ClampSampler = sampler_state { Texture = <Grid>; AddressU = Clamp; AddressV = Clamp; };
sampler2D BorderSampler = sampler_state { Texture = <Grid>; AddressU = Border; AddressV = Border; BorderColor = 0xFF00FF00; };
sampler2D BorderFloat = sampler_state { Texture = <Grid>; AddressU = Border; AddressV = Border; BorderColor = float4(0.25, 0.5, 0.75, 1); };
sampler2D BorderDefault = sampler_state { Texture = <Grid>; AddressU = Border; AddressV = Clamp; };
sampler2D MirrorOnceSampler = sampler_state { Texture = <Grid>; AddressU = MirrorOnce; AddressV = MirrorOnce; };
sampler2D PerAxis = sampler_state { Texture = <Grid>; AddressU = Wrap; AddressV = Clamp; };
sampler2D PerAxisMirror = sampler_state { Texture = <Grid>; AddressU = Clamp; AddressV = Mirror; };
Texture2D Grid10;
SamplerState Wrap10 { Filter = MIN_MAG_MIP_POINT; AddressU = WRAP; AddressV = WRAP; };
SamplerState Mirror10 { Filter = MIN_MAG_MIP_POINT; AddressU = MIRROR; AddressV = MIRROR; };
SamplerState Clamp10 { Filter = MIN_MAG_MIP_POINT; AddressU = CLAMP; AddressV = CLAMP; };
SamplerState Border10 { Filter = MIN_MAG_MIP_POINT; AddressU = BORDER; AddressV = BORDER; BorderColor = float4(1, 0.5, 0.25, 0); };
SamplerState MirrorOnce10 { Filter = MIN_MAG_MIP_POINT; AddressU = MIRROR_ONCE; AddressV = MIRROR_ONCE; };
float One = 1;

float4 WrapPositive() : COLOR { return tex2D(WrapSampler, float2(1.3, 2.6) * One); }
technique WrapPositive < float4 Expected = {1, 2, 0, 1}; > { pass { PS3(WrapPositive); } }

float4 WrapNegative() : COLOR { return tex2D(WrapSampler, float2(-0.3, -1.9) * One); }
technique WrapNegative < float4 Expected = {2, 0, 0, 1}; > { pass { PS3(WrapNegative); } }

float4 MirrorOnceOver() : COLOR { return tex2D(MirrorSampler, float2(1.3, 1.9) * One); }
technique MirrorOnceOver < float4 Expected = {2, 0, 0, 1}; > { pass { PS3(MirrorOnceOver); } }

float4 MirrorNegative() : COLOR { return tex2D(MirrorSampler, float2(-0.3, -0.9) * One); }
technique MirrorNegative < float4 Expected = {1, 3, 0, 1}; > { pass { PS3(MirrorNegative); } }

float4 MirrorTwice() : COLOR { return tex2D(MirrorSampler, float2(2.3, 3.3) * One); }
technique MirrorTwice < float4 Expected = {1, 2, 0, 1}; > { pass { PS3(MirrorTwice); } }

float4 ClampHigh() : COLOR { return tex2D(ClampSampler, float2(1.3, 5) * One); }
technique ClampHigh < float4 Expected = {3, 3, 0, 1}; > { pass { PS3(ClampHigh); } }

float4 ClampLow() : COLOR { return tex2D(ClampSampler, float2(-0.3, -7) * One); }
technique ClampLow < float4 Expected = {0, 0, 0, 1}; > { pass { PS3(ClampLow); } }

float4 BorderColour() : COLOR { return tex2D(BorderSampler, float2(1.3, 0.5) * One); }
technique BorderColour < float4 Expected = {0, 1, 0, 1}; > { pass { PS3(BorderColour); } }

float4 BorderInside() : COLOR { return tex2D(BorderSampler, float2(0.3, 0.6) * One); }
technique BorderInside < float4 Expected = {1, 2, 0, 1}; > { pass { PS3(BorderInside); } }

float4 BorderColourFloat() : COLOR { return tex2D(BorderFloat, float2(0.5, -0.2) * One); }
technique BorderColourFloat < float4 Expected = {0.25, 0.5, 0.75, 1}; > { pass { PS3(BorderColourFloat); } }

float4 BorderColourDefault() : COLOR { return tex2D(BorderDefault, float2(-0.5, 0.5) * One); }
technique BorderColourDefault < float4 Expected = {0, 0, 0, 0}; > { pass { PS3(BorderColourDefault); } }

float4 MirrorOnceNegative() : COLOR { return tex2D(MirrorOnceSampler, float2(-0.3, -0.9) * One); }
technique MirrorOnceNegative < float4 Expected = {1, 3, 0, 1}; > { pass { PS3(MirrorOnceNegative); } }

float4 MirrorOnceClamps() : COLOR { return tex2D(MirrorOnceSampler, float2(1.3, -1.7) * One); }
technique MirrorOnceClamps < float4 Expected = {3, 3, 0, 1}; > { pass { PS3(MirrorOnceClamps); } }

float4 PerAxisModes() : COLOR { return tex2D(PerAxis, float2(1.3, 1.3) * One); }
technique PerAxisModes < float4 Expected = {1, 3, 0, 1}; > { pass { PS3(PerAxisModes); } }

float4 PerAxisMirrorModes() : COLOR { return tex2D(PerAxisMirror, float2(-1, 1.3) * One); }
technique PerAxisMirrorModes < float4 Expected = {0, 2, 0, 1}; > { pass { PS3(PerAxisMirrorModes); } }

float4 SampleWrap() : SV_Target { return Grid10.Sample(Wrap10, float2(1.3, -0.3) * One); }
technique SampleWrap < float4 Expected = {1, 2, 0, 1}; > { pass { PS4(SampleWrap); } }

float4 SampleMirror() : SV_Target { return Grid10.Sample(Mirror10, float2(1.3, -0.3) * One); }
technique SampleMirror < float4 Expected = {2, 1, 0, 1}; > { pass { PS4(SampleMirror); } }

float4 SampleClamp() : SV_Target { return Grid10.Sample(Clamp10, float2(1.3, -0.3) * One); }
technique SampleClamp < float4 Expected = {3, 0, 0, 1}; > { pass { PS4(SampleClamp); } }

float4 SampleBorder() : SV_Target { return Grid10.Sample(Border10, float2(1.3, 0.5) * One); }
technique SampleBorder < float4 Expected = {1, 0.5, 0.25, 0}; > { pass { PS4(SampleBorder); } }

float4 SampleMirrorOnce() : SV_Target { return Grid10.Sample(MirrorOnce10, float2(-0.3, 1.3) * One); }
technique SampleMirrorOnce < float4 Expected = {1, 3, 0, 1}; > { pass { PS4(SampleMirrorOnce); } }

float4 SampleLevelWrap() : SV_Target { return Grid10.SampleLevel(Wrap10, float2(1.75, -0.25) * One, 1); }
technique SampleLevelWrap < float4 Expected = {1, 1, 1, 1}; > { pass { PS4(SampleLevelWrap); } }

