// Positions: VPOS (ps_3_0: the pixel's integer coordinates, (0, 0) at the top-left, y growing
// downwards), SV_Position in a pixel shader (ps_4_0: the pixel centre, x + 0.5, y + 0.5, z the
// depth, w 1 for w = 1 vertices), and where a vertex shader's clip-space POSITION lands: Direct3D's
// clip space has +y up, and z / w in [0, 1] becomes the depth.
#include "../conformance.fxh"

float4 VposPS(float2 vpos : VPOS) : COLOR { return float4(vpos, 0, 1); }
technique VposTopLeft < float4 Expected = {0, 0, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {0, 0}; > { pass { PS3(VposPS); } }
technique VposGrowsDownwards < float4 Expected = {1, 3, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {1, 3}; > { pass { PS3(VposPS); } }
technique VposGrowsRightwards < float4 Expected = {3, 2, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 2}; > { pass { PS3(VposPS); } }
technique VposOnAWideTarget < float4 Expected = {6, 1, 0, 1}; int2 Size = {8, 2}; int2 Pixel = {6, 1}; > { pass { PS3(VposPS); } }

float4 Vpos4PS(float4 vpos : VPOS) : COLOR { return float4(vpos.xy, 0, 1); }
technique VposAsFloat4 < float4 Expected = {2, 1, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {2, 1}; > { pass { PS3(Vpos4PS); } }

float4 SvPositionPS(float4 pos : SV_Position) : SV_Target { return pos; }
technique SvPositionPixelCentre < float4 Expected = {2.5, 1.5, 0.5, 1}; int2 Size = {4, 4}; int2 Pixel = {2, 1}; > { pass { PS4(SvPositionPS); } }
technique SvPositionBottomRow < float4 Expected = {0.5, 3.5, 0.5, 1}; int2 Size = {4, 4}; int2 Pixel = {0, 3}; > { pass { PS4(SvPositionPS); } }

struct ShrinkOut { float4 pos : POSITION; float2 uv : TEXCOORD0; };
ShrinkOut TopRightVS(float4 p : POSITION, float2 uv : TEXCOORD0) { ShrinkOut o; o.pos = float4(p.xy * 0.5 + 0.5, p.zw); o.uv = uv; return o; }
float4 OnePS() : COLOR { return 1; }
technique ClipSpaceYIsUpDrawn < float4 Expected = {1, 1, 1, 1}; int2 Size = {4, 4}; int2 Pixel = {3, 0}; >
{ pass { VertexShader = compile vs_3_0 TopRightVS(); PixelShader = compile ps_3_0 OnePS(); } }
technique ClipSpaceYIsUpUntouched < float4 Expected = {-9, -9, -9, -9}; int2 Size = {4, 4}; int2 Pixel = {0, 3}; >
{ pass { VertexShader = compile vs_3_0 TopRightVS(); PixelShader = compile ps_3_0 OnePS(); } }
technique ClipSpaceXIsRight < float4 Expected = {-9, -9, -9, -9}; int2 Size = {4, 4}; int2 Pixel = {1, 1}; >
{ pass { VertexShader = compile vs_3_0 TopRightVS(); PixelShader = compile ps_3_0 OnePS(); } }

ShrinkOut HomogeneousVS(float4 p : POSITION, float2 uv : TEXCOORD0) { ShrinkOut o; o.pos = p * 2; o.uv = uv; return o; }
float4 UvPS(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0, 1); }
technique PerspectiveDivide < float4 Expected = {0.625, 0.375, 0, 1}; float ExpectedDepth = 0.5; int2 Size = {4, 4}; int2 Pixel = {2, 1}; >
{ pass { VertexShader = compile vs_3_0 HomogeneousVS(); PixelShader = compile ps_3_0 UvPS(); } }

technique DepthFromPositionZ < float ExpectedDepth = 0.5; int2 Size = {2, 2}; > { pass { PS3(UvPS); } }

ShrinkOut DepthVS(float4 p : POSITION, float2 uv : TEXCOORD0) { ShrinkOut o; o.pos = float4(p.xy, 0.25, 1); o.uv = uv; return o; }
technique DepthZeroToOne < float ExpectedDepth = 0.25; int2 Size = {2, 2}; >
{ pass { VertexShader = compile vs_3_0 DepthVS(); PixelShader = compile ps_3_0 UvPS(); } }

struct Pos4Out { float4 pos : SV_Position; float2 uv : TEXCOORD0; };
Pos4Out DepthVS4(float4 p : POSITION, float2 uv : TEXCOORD0) { Pos4Out o; o.pos = float4(p.xy, 0.75, 1); o.uv = uv; return o; }
float4 DepthPS4(float4 pos : SV_Position) : SV_Target { return float4(pos.z, pos.w, 0, 1); }
technique SvPositionDepth < float4 Expected = {0.75, 1, 0, 1}; float ExpectedDepth = 0.75; >
{ pass { SetVertexShader(CompileShader(vs_4_0, DepthVS4())); SetPixelShader(CompileShader(ps_4_0, DepthPS4())); } }
