// Direct3D 9 depth states.  Microsoft, "D3DRENDERSTATETYPE": ZEnable (TRUE with the automatic
// depth buffer FX Composer creates), ZWriteEnable (default TRUE; "if FALSE, depth comparisons are
// still made ... but depth values are not written", RenderStateManager.ZBufferWriteEnable: only
// "assuming that depth buffering is taking place"), ZFunc (D3DCMPFUNC, default LESSEQUAL:
// "accept the new pixel if its value is ..." the stored one).  "Depth Bias (Direct3D 9)":
// offset = m * SlopeScaleDepthBias + DepthBias, added to the pixel's depth (in depth units, 0..1),
// m = max(|dz/dx|, |dz/dy|) the triangle's depth slope in pixels.
//
// The ZFunc cases: pass Base writes depth 0.5; passes Near (z = 0.25), Equal (0.5) and Far (0.75)
// then add red, green and blue where ZFunc passes (depth writes off), so the colour says which
// of "new < stored", "new = stored", "new > stored" the function accepts.
#include "states.fxh"

#define ADD ZWriteEnable = false; AlphaBlendEnable = true; SrcBlend = One; DestBlend = One
#define BASE pass Base { DRAW(0.5, float4(0, 0, 0, 0)); }
#define PROBES(f) pass Near { DRAW(0.25, float4(1, 0, 0, 0)); ADD; ZFunc = f; } \
    pass Equal { DRAW(0.5, float4(0, 1, 0, 0)); ADD; ZFunc = f; } \
    pass Far { DRAW(0.75, float4(0, 0, 1, 0)); ADD; ZFunc = f; }
#define PROBE_SCRIPT CLEAR(Black) "Pass=Base; Pass=Near; Pass=Equal; Pass=Far;"
#define TWO_SCRIPT CLEAR(Black) "Pass=Base; Pass=Probe;"

technique ZFuncNever < float4 Expected = {0, 0, 0, 0}; string Script = PROBE_SCRIPT; > { BASE PROBES(Never) }
technique ZFuncLess < float4 Expected = {1, 0, 0, 0}; string Script = PROBE_SCRIPT; > { BASE PROBES(Less) }
technique ZFuncEqual < float4 Expected = {0, 1, 0, 0}; string Script = PROBE_SCRIPT; > { BASE PROBES(Equal) }
technique ZFuncLessEqual < float4 Expected = {1, 1, 0, 0}; string Script = PROBE_SCRIPT; > { BASE PROBES(LessEqual) }
technique ZFuncGreater < float4 Expected = {0, 0, 1, 0}; string Script = PROBE_SCRIPT; > { BASE PROBES(Greater) }
technique ZFuncNotEqual < float4 Expected = {1, 0, 1, 0}; string Script = PROBE_SCRIPT; > { BASE PROBES(NotEqual) }
technique ZFuncGreaterEqual < float4 Expected = {0, 1, 1, 0}; string Script = PROBE_SCRIPT; > { BASE PROBES(GreaterEqual) }
technique ZFuncAlways < float4 Expected = {1, 1, 1, 0}; string Script = PROBE_SCRIPT; > { BASE PROBES(Always) }

technique ZFuncDefaultIsLessEqual < float4 Expected = {1, 1, 0, 0}; string Script = PROBE_SCRIPT; >
{
    BASE
    pass Near { DRAW(0.25, float4(1, 0, 0, 0)); ADD; }
    pass Equal { DRAW(0.5, float4(0, 1, 0, 0)); ADD; }
    pass Far { DRAW(0.75, float4(0, 0, 1, 0)); ADD; }
}

// Base at 0.25 without depth writes: the probe at 0.5 still passes Less against the cleared 1
technique ZWriteEnableFalse < float4 Expected = {0, 1, 0, 0}; string Script = TWO_SCRIPT; >
{
    pass Base { DRAW(0.25, float4(0, 0, 0, 0)); ZWriteEnable = false; }
    pass Probe { DRAW(0.5, float4(0, 1, 0, 0)); ZFunc = Less; }
}

technique ZEnableFalseIgnoresZFunc < float4 Expected = {0, 1, 0, 0}; string Script = TWO_SCRIPT; >
{
    BASE
    pass Probe { DRAW(0.75, float4(0, 1, 0, 0)); ZEnable = false; ZFunc = Less; }
}

technique ZEnableFalseWritesNoDepth < float4 Expected = {0, 1, 0, 0}; string Script = TWO_SCRIPT; >
{
    pass Base { DRAW(0.25, float4(0, 0, 0, 0)); ZEnable = false; ZWriteEnable = true; }
    pass Probe { DRAW(0.5, float4(0, 1, 0, 0)); ZFunc = Less; }
}

// a negative bias moves the probe towards the viewer, a positive one away
technique DepthBiasNegativeIsNearer < float4 Expected = {0, 1, 0, 0}; string Script = TWO_SCRIPT; >
{
    BASE
    pass Probe { DRAW(0.5, float4(0, 1, 0, 0)); ZFunc = Less; DepthBias = -0.0625; }
}

technique DepthBiasPositiveIsFarther < float4 Expected = {0, 1, 0, 0}; string Script = TWO_SCRIPT; >
{
    BASE
    pass Probe { DRAW(0.5, float4(0, 1, 0, 0)); ZFunc = Greater; DepthBias = 0.0625; }
}

// ---- magnitudes, read back from depth targets: z + DepthBias, z + m * SlopeScaleDepthBias

texture C : RENDERCOLORTARGET < int2 Dimensions = {1, 1}; string Format = "A32B32G32R32F"; >;
texture D24 : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {1, 1}; string Format = "D24S8"; >;
texture D16 : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {1, 1}; string Format = "D16"; >;
texture D32 : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {1, 1}; string Format = "D32"; >;
texture C4 : RENDERCOLORTARGET < int2 Dimensions = {4, 4}; string Format = "A32B32G32R32F"; >;
texture D4 : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {4, 4}; string Format = "D24S8"; >;

technique DepthBiasMagnitudeD24 < float Expected_D24 = 0.375;
    string Script = "RenderColorTarget0=C; RenderDepthStencilTarget=D24; ClearSetDepth=DepthOne; Clear=Depth; Pass=P;"; >
{ pass P { DRAW(0.25, float4(0, 1, 0, 0)); ZFunc = Always; DepthBias = 0.125; } }

technique DepthBiasMagnitudeD16 < float Expected_D16 = 0.375; float Tolerance = 2e-5;
    string Script = "RenderColorTarget0=C; RenderDepthStencilTarget=D16; ClearSetDepth=DepthOne; Clear=Depth; Pass=P;"; >
{ pass P { DRAW(0.25, float4(0, 1, 0, 0)); ZFunc = Always; DepthBias = 0.125; } }

technique DepthBiasMagnitudeD32 < float Expected_D32 = 0.375;
    string Script = "RenderColorTarget0=C; RenderDepthStencilTarget=D32; ClearSetDepth=DepthOne; Clear=Depth; Pass=P;"; >
{ pass P { DRAW(0.25, float4(0, 1, 0, 0)); ZFunc = Always; DepthBias = 0.125; } }

// z = 0.5 + 0.25 x over 4 pixels: m = 0.125 per pixel, pixel 0's z is 0.3125
technique SlopeScaleDepthBiasMagnitude < float Expected_D4 = 0.4375; int2 Pixel = {0, 0};
    string Script = "RenderColorTarget0=C4; RenderDepthStencilTarget=D4; ClearSetDepth=DepthOne; Clear=Depth; Pass=P;"; >
{ pass P { VertexShader = compile vs_3_0 Sloped(0.5, 0.25); PixelShader = compile ps_3_0 Flat(float4(0, 1, 0, 0)); ZFunc = Always; SlopeScaleDepthBias = 1; } }
