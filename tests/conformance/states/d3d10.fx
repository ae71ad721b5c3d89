// Direct3D 10 state objects.  Microsoft, D3D10_DEPTH_STENCIL_DESC: DepthEnable TRUE, DepthWriteMask
// ALL, DepthFunc LESS (Direct3D 9's ZFunc defaults to LESSEQUAL), StencilEnable FALSE, masks 0xFF,
// ops KEEP, funcs ALWAYS; FrontFace for clockwise (front-facing) triangles, BackFace for the
// others; the reference is SetDepthStencilState's second argument.  D3D10_BLEND_DESC: BlendEnable
// FALSE, SrcBlend / SrcBlendAlpha ONE, DestBlend / DestBlendAlpha ZERO, ops ADD,
// RenderTargetWriteMask 0x0F; colour and alpha always blend separately; BLEND_FACTOR is
// SetBlendState's float4.  D3D10_RASTERIZER_DESC: DepthBias (INT) in units of the smallest
// depth step, 2^-24 for a 24-bit UNORM depth buffer.  A NULL object is the all-defaults state.
// The back buffer is cleared to Dest = (0.25, 0.5, 0.125, 0.25); passes draw Src = (0.5, 0.25,
// 0.75, 0.875) or Other = (0, 1, 0, 1).
#include "states.fxh"

float4 Dest = {0.25, 0.5, 0.125, 0.25};
int S0 = 0;
int S90 = 0x5A;
#define SRC float4(0.5, 0.25, 0.75, 0.875)
#define OTHER float4(0, 1, 0, 1)
#define TWO_SCRIPT CLEAR(Dest) "Pass=A; Pass=B;"
#define ONE_SCRIPT CLEAR(Dest) "Pass=P;"
#define CLEAR_STENCIL(s) "ClearSetColor=Black; ClearSetDepth=DepthOne; ClearSetStencil=" #s "; Clear=Color; Clear=Depth; Clear=Stencil;"
#define BLEND(obj) SetBlendState(obj, float4(0, 0, 0, 0), 0xFFFFFFFF)

DepthStencilState LessEqual { DepthFunc = LESS_EQUAL; };
DepthStencilState NoDepthWrite { DepthWriteMask = ZERO; };
DepthStencilState NoDepth { DepthEnable = FALSE; };
RasterizerState NoCull { CullMode = NONE; };
RasterizerState PullNearer { DepthBias = -65536; };

// ---- depth

technique10 DefaultDepthFuncIsLess < float4 Expected = {0.5, 0.25, 0.75, 0.875}; string Script = TWO_SCRIPT; >
{ pass A { DRAW10(0.5, SRC); } pass B { DRAW10(0.5, OTHER); } }

technique10 NullDepthStencilStateIsDefault < float4 Expected = {0.5, 0.25, 0.75, 0.875}; string Script = TWO_SCRIPT; >
{ pass A { DRAW10(0.5, SRC); } pass B { DRAW10(0.5, OTHER); SetDepthStencilState(NULL, 0); } }

technique10 DepthFuncLessEqual < float4 Expected = {0, 1, 0, 1}; string Script = TWO_SCRIPT; >
{ pass A { DRAW10(0.5, SRC); } pass B { DRAW10(0.5, OTHER); SetDepthStencilState(LessEqual, 0); } }

technique10 DepthWriteMaskZero < float4 Expected = {0, 1, 0, 1}; string Script = TWO_SCRIPT; >
{ pass A { DRAW10(0.25, SRC); SetDepthStencilState(NoDepthWrite, 0); } pass B { DRAW10(0.5, OTHER); } }

technique10 DepthEnableFalse < float4 Expected = {0, 1, 0, 1}; string Script = TWO_SCRIPT; >
{ pass A { DRAW10(0.25, SRC); } pass B { DRAW10(0.75, OTHER); SetDepthStencilState(NoDepth, 0); } }

// -65536 * r = -1/256 (r = 2^-24 for D24): B passes LESS at A's depth
technique10 RasterizerDepthBiasNegativeIsNearer < float4 Expected = {0, 1, 0, 1}; string Script = TWO_SCRIPT; >
{ pass A { DRAW10(0.5, SRC); } pass B { DRAW10(0.5, OTHER); SetRasterizerState(PullNearer); } }

// read back: 0.25 + 65536 / (2^24 - 1)
texture C : RENDERCOLORTARGET < int2 Dimensions = {1, 1}; string Format = "A32B32G32R32F"; >;
texture D24 : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {1, 1}; string Format = "D24S8"; >;
RasterizerState PushFarther { DepthBias = 65536; };
DepthStencilState DepthAlways { DepthFunc = ALWAYS; };
technique10 RasterizerDepthBiasMagnitude < float Expected_D24 = 0.25390626;
    string Script = "RenderColorTarget0=C; RenderDepthStencilTarget=D24; ClearSetDepth=DepthOne; Clear=Depth; Pass=P;"; >
{ pass P { DRAW10(0.25, float4(0, 0, 0, 0)); SetRasterizerState(PushFarther); SetDepthStencilState(DepthAlways, 0); } }

// ---- blending

BlendState Over { BlendEnable[0] = TRUE; SrcBlend = SRC_ALPHA; DestBlend = INV_SRC_ALPHA; };
BlendState Factor { BlendEnable[0] = TRUE; SrcBlend = BLEND_FACTOR; DestBlend = ZERO; SrcBlendAlpha = BLEND_FACTOR; DestBlendAlpha = ZERO; };
BlendState RevSubMax { BlendEnable[0] = TRUE; SrcBlend = INV_SRC_ALPHA; DestBlend = ONE; BlendOp = REV_SUBTRACT;
                       SrcBlendAlpha = ONE; DestBlendAlpha = ONE; BlendOpAlpha = MAX; };
BlendState RedBlue { RenderTargetWriteMask[0] = 5; };
BlendState Off { BlendEnable[0] = FALSE; SrcBlend = ZERO; DestBlend = ONE; };

// colour Src * As + Dest * (1 - As); alpha keeps the default ONE / ZERO: As
technique10 BlendAlphaUsesItsOwnFactors < float4 Expected = {0.46875, 0.28125, 0.671875, 0.875}; string Script = ONE_SCRIPT; >
{ pass P { DRAW10(0.5, SRC); SetDepthStencilState(NoDepth, 0); BLEND(Over); } }

technique10 BlendFactorFromSetBlendState < float4 Expected = {0.125, 0.125, 0.5625, 0.875}; string Script = ONE_SCRIPT; >
{ pass P { DRAW10(0.5, SRC); SetDepthStencilState(NoDepth, 0); SetBlendState(Factor, float4(0.25, 0.5, 0.75, 1), 0xFFFFFFFF); } }

technique10 BlendOpRevSubtractAlphaMax < float4 Expected = {0.1875, 0.46875, 0.03125, 0.875}; string Script = ONE_SCRIPT; >
{ pass P { DRAW10(0.5, SRC); SetDepthStencilState(NoDepth, 0); BLEND(RevSubMax); } }

technique10 RenderTargetWriteMask < float4 Expected = {0.5, 0.5, 0.75, 0.25}; string Script = ONE_SCRIPT; >
{ pass P { DRAW10(0.5, SRC); SetDepthStencilState(NoDepth, 0); BLEND(RedBlue); } }

technique10 BlendEnableFalse < float4 Expected = {0.5, 0.25, 0.75, 0.875}; string Script = ONE_SCRIPT; >
{ pass P { DRAW10(0.5, SRC); SetDepthStencilState(NoDepth, 0); BLEND(Off); } }

// BlendEnable and RenderTargetWriteMask per target: T0 unblended, T1 blended (One, One), red
// and green only
texture T0 : RENDERCOLORTARGET < int2 Dimensions = {1, 1}; string Format = "A32B32G32R32F"; >;
texture T1 : RENDERCOLORTARGET < int2 Dimensions = {1, 1}; string Format = "A32B32G32R32F"; >;
struct Two4 { float4 a : SV_Target0; float4 b : SV_Target1; };
Two4 FlatTwo4(uniform float4 a, uniform float4 b) { Two4 o; o.a = a; o.b = b; return o; }
BlendState SecondOnly { BlendEnable[0] = FALSE; BlendEnable[1] = TRUE; SrcBlend = ONE; DestBlend = ONE; RenderTargetWriteMask[1] = 3; };
technique10 PerTargetBlendEnableAndWriteMask < float4 Expected_T0 = {0.5, 0.25, 0.75, 0.875}; float4 Expected_T1 = {0.75, 0.75, 0.125, 0.25};
    string Script = "RenderColorTarget0=T0; RenderColorTarget1=T1; ClearSetColor=Dest; Clear=Color0; Clear=Color1; Pass=P;"; >
{ pass P { SetVertexShader(CompileShader(vs_4_0, QuadAt4(0.5, 1))); SetGeometryShader(NULL); SetPixelShader(CompileShader(ps_4_0, FlatTwo4(SRC, SRC)));
           SetDepthStencilState(NoDepth, 0); BLEND(SecondOnly); } }

// ---- stencil (read back into red, states.fxh)

DepthStencilState Replace { DepthEnable = FALSE; StencilEnable = TRUE; FrontFaceStencilPass = REPLACE; BackFaceStencilPass = ZERO; };
DepthStencilState BackInvert { DepthEnable = FALSE; StencilEnable = TRUE; FrontFaceStencilPass = REPLACE; BackFaceStencilPass = INVERT; };
DepthStencilState WriteLow { DepthEnable = FALSE; StencilEnable = TRUE; StencilWriteMask = 0x0F; FrontFaceStencilPass = REPLACE; };

technique10 StencilRefFromSetDepthStencilState < float Expected = 7; string Script = CLEAR_STENCIL(S90) "Pass=Op;" READ_PASSES; >
{ pass Op { DRAW10(0.5, float4(0, 0, 0, 0)); SetDepthStencilState(Replace, 7); } READ_STENCIL }

technique10 BackFaceStencilOps < float Expected = 165; string Script = CLEAR_STENCIL(S90) "Pass=Op;" READ_PASSES; >
{ pass Op { DRAW10_BACK(0.5, float4(0, 0, 0, 0)); SetRasterizerState(NoCull); SetDepthStencilState(BackInvert, 7); } READ_STENCIL }

technique10 StencilWriteMask10 < float Expected = 15; string Script = CLEAR_STENCIL(S0) "Pass=Op;" READ_PASSES; >
{ pass Op { DRAW10(0.5, float4(0, 0, 0, 0)); SetDepthStencilState(WriteLow, 255); } READ_STENCIL }

// FrontCounterClockwise = TRUE: the counter-clockwise quad is the front face and takes FrontFace's REPLACE
RasterizerState NoCullCCWFront { CullMode = NONE; FrontCounterClockwise = TRUE; };
technique10 FrontCounterClockwiseSwapsStencilFaces < float Expected = 7; string Script = CLEAR_STENCIL(S90) "Pass=Op;" READ_PASSES; >
{ pass Op { DRAW10_BACK(0.5, float4(0, 0, 0, 0)); SetRasterizerState(NoCullCCWFront); SetDepthStencilState(BackInvert, 7); } READ_STENCIL }
