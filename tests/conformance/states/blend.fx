// Direct3D 9 blending and colour writes.  The back buffer is cleared to Dest = (0.25, 0.5, 0.125,
// 0.25), then one pass draws Src = (0.5, 0.25, 0.75, 0.875) with the states under test.
// Microsoft, "D3DBLEND", "D3DBLENDOP", "Alpha Blending State (Direct3D 9)":
//   result = Src * SrcBlend  BlendOp  Dest * DestBlend, per channel; a factor's alpha part
//   weights alpha; SRCALPHASAT = (f, f, f, 1), f = min(As, 1 - Ad); BOTHSRCALPHA sets SrcBlend to
//   As and DestBlend to 1 - As (BOTHINVSRCALPHA the reverse), whatever DestBlend says;
//   BLENDFACTOR is the D3DCOLOR BlendFactor (0xAARRGGBB, each byte / 255); MIN and MAX ignore
//   the factors.  With SeparateAlphaBlendEnable = FALSE, alpha blends with SrcBlend, DestBlend
//   and BlendOp; with TRUE, with SrcBlendAlpha, DestBlendAlpha and BlendOpAlpha.
// "D3DRENDERSTATETYPE": AlphaBlendEnable defaults to FALSE; ColorWriteEnable (RED 1, GREEN 2,
// BLUE 4, ALPHA 8) masks the channels of render target 0, ColorWriteEnable1 those of target 1;
// "D3DRS_COLORWRITEENABLE ... does not affect Clear".
#include "states.fxh"

float4 Dest = {0.25, 0.5, 0.125, 0.25};
float4 Other = {0.75, 0.625, 0.5, 0.375};
#define SRC float4(0.5, 0.25, 0.75, 0.875)
#define SRC2 float4(0.125, 0.375, 0.625, 0.5)
#define BLEND(s, d) ZEnable = false; AlphaBlendEnable = true; SrcBlend = s; DestBlend = d

texture T0 : RENDERCOLORTARGET < int2 Dimensions = {1, 1}; string Format = "A32B32G32R32F"; >;
texture T1 : RENDERCOLORTARGET < int2 Dimensions = {1, 1}; string Format = "A32B32G32R32F"; >;

// ---- source factors (DestBlend = Zero: the result is Src * factor)

technique SrcColor < float4 Expected = {0.25, 0.0625, 0.5625, 0.765625}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(SrcColor, Zero); } }

technique InvSrcColor < float4 Expected = {0.25, 0.1875, 0.1875, 0.109375}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(InvSrcColor, Zero); } }

technique SrcAlpha < float4 Expected = {0.4375, 0.21875, 0.65625, 0.765625}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(SrcAlpha, Zero); } }

technique InvSrcAlpha < float4 Expected = {0.0625, 0.03125, 0.09375, 0.109375}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(InvSrcAlpha, Zero); } }

technique DestAlpha < float4 Expected = {0.125, 0.0625, 0.1875, 0.21875}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(DestAlpha, Zero); } }

technique InvDestAlpha < float4 Expected = {0.375, 0.1875, 0.5625, 0.65625}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(InvDestAlpha, Zero); } }

technique DestColor < float4 Expected = {0.125, 0.125, 0.09375, 0.21875}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(DestColor, Zero); } }

technique InvDestColor < float4 Expected = {0.375, 0.125, 0.65625, 0.65625}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(InvDestColor, Zero); } }

// f = min(0.875, 1 - 0.25) = 0.75; alpha is weighted by 1
technique SrcAlphaSat < float4 Expected = {0.375, 0.1875, 0.5625, 0.875}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(SrcAlphaSat, Zero); } }

// 0x40C08020: A = 64, R = 192, G = 128, B = 32 (/ 255)
technique BlendFactor < float4 Expected = {0.376470588, 0.125490196, 0.0941176471, 0.219607843}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(BlendFactor, Zero); BlendFactor = 0x40C08020; } }

technique InvBlendFactor < float4 Expected = {0.123529412, 0.124509804, 0.655882353, 0.655392157}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(InvBlendFactor, Zero); BlendFactor = 0x40C08020; } }

// ---- destination factors (SrcBlend = Zero: the result is Dest * factor)

technique DestBlendSrcColor < float4 Expected = {0.125, 0.125, 0.09375, 0.21875}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(Zero, SrcColor); } }

// ---- the obsolete pair factors: DestBlend (Zero here) is overridden

technique BothSrcAlpha < float4 Expected = {0.46875, 0.28125, 0.671875, 0.796875}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(BothSrcAlpha, Zero); } }

technique BothInvSrcAlpha < float4 Expected = {0.28125, 0.46875, 0.203125, 0.328125}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(BothInvSrcAlpha, Zero); } }

// ---- blend operations

technique BlendOpAdd < float4 Expected = {0.3125, 0.3125, 0.578125, 0.828125}; string Script = CLEAR(Dest) "Pass=P;"; string Note = "Src * Src + Dest * Dest"; >
{ pass P { DRAW(0.5, SRC); BLEND(SrcColor, DestColor); BlendOp = Add; } }

technique BlendOpSubtract < float4 Expected = {0.46875, 0.1875, 0.734375, 0.84375}; string Script = CLEAR(Dest) "Pass=P;"; string Note = "Src - Dest * (1 - As)"; >
{ pass P { DRAW(0.5, SRC); BLEND(One, InvSrcAlpha); BlendOp = Subtract; } }

technique BlendOpRevSubtract < float4 Expected = {0.1875, 0.46875, 0.03125, 0.140625}; string Script = CLEAR(Dest) "Pass=P;"; string Note = "Dest - Src * (1 - As)"; >
{ pass P { DRAW(0.5, SRC); BLEND(InvSrcAlpha, One); BlendOp = RevSubtract; } }

technique BlendOpMin < float4 Expected = {0.25, 0.25, 0.125, 0.25}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(Zero, Zero); BlendOp = Min; } }

technique BlendOpMax < float4 Expected = {0.5, 0.5, 0.75, 0.875}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(Zero, Zero); BlendOp = Max; } }

// ---- separate alpha

technique SeparateAlpha < float4 Expected = {0.25, 0.0625, 0.5625, 0.25}; string Script = CLEAR(Dest) "Pass=P;"; string Note = "colour Src * Src, alpha Dest"; >
{ pass P { DRAW(0.5, SRC); BLEND(SrcColor, Zero); SeparateAlphaBlendEnable = true; SrcBlendAlpha = Zero; DestBlendAlpha = One; } }

technique SeparateAlphaBlendOp < float4 Expected = {0.25, 0.5, 0.125, 0.875}; string Script = CLEAR(Dest) "Pass=P;"; string Note = "colour Dest (Add), alpha max(As, Ad)"; >
{ pass P { DRAW(0.5, SRC); BLEND(Zero, One); SeparateAlphaBlendEnable = true; SrcBlendAlpha = Zero; DestBlendAlpha = Zero; BlendOpAlpha = Max; } }

technique AlphaStatesIgnoredWithoutSeparateAlpha < float4 Expected = {0.25, 0.0625, 0.5625, 0.765625}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(SrcColor, Zero); SrcBlendAlpha = Zero; DestBlendAlpha = One; BlendOpAlpha = Max; } }

technique BlendingOffByDefault < float4 Expected = {0.5, 0.25, 0.75, 0.875}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); ZEnable = false; SrcBlend = Zero; DestBlend = One; } }

// ---- colour writes

technique ColorWriteRedBlue < float4 Expected = {0.5, 0.5, 0.75, 0.25}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); ZEnable = false; ColorWriteEnable = Red | Blue; } }

technique ColorWriteAlphaWithBlending < float4 Expected = {0.25, 0.5, 0.125, 0.765625}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); BLEND(SrcColor, Zero); ColorWriteEnable = Alpha; } }

technique ColorWriteNone < float4 Expected = {0.25, 0.5, 0.125, 0.25}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, SRC); ZEnable = false; ColorWriteEnable = 0; } }

// target 1 keeps Dest's red and blue
technique ColorWriteEnable1 < float4 Expected_T0 = {0.5, 0.25, 0.75, 0.875}; float4 Expected_T1 = {0.25, 0.375, 0.125, 0.5};
    string Script = "RenderColorTarget0=T0; RenderColorTarget1=T1; ClearSetColor=Dest; Clear=Color0; Clear=Color1; Pass=P;"; >
{ pass P { VertexShader = compile vs_3_0 QuadAt(0.5, 1); PixelShader = compile ps_3_0 FlatTwo(SRC, SRC2); ZEnable = false; ColorWriteEnable1 = Green | Alpha; } }

// Direct3D 9 blends every bound target alike
technique BlendAppliesToEveryTarget < float4 Expected_T0 = {0.53125, 0.3125, 0.765625, 0.90625}; float4 Expected_T1 = {0.25, 0.625, 0.6875, 0.625};
    string Script = "RenderColorTarget0=T0; RenderColorTarget1=T1; ClearSetColor=Dest; Clear=Color0; Clear=Color1; Pass=P;"; >
{ pass P { VertexShader = compile vs_3_0 QuadAt(0.5, 1); PixelShader = compile ps_3_0 FlatTwo(SRC, SRC2); BLEND(One, InvSrcAlpha); } }

// the pass's ColorWriteEnable = 0 is in force when its script clears after the draw
technique ClearIgnoresColorWriteEnable < float4 Expected = {0.75, 0.625, 0.5, 0.375}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P < string Script = "Draw=Geometry; ClearSetColor=Other; Clear=Color;"; > { DRAW(0.5, SRC); ZEnable = false; ColorWriteEnable = 0; } }
