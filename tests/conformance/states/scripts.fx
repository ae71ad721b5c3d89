// DXSAS Script annotations (reference/DXSAS.md §4; Microsoft DirectX 9 SDK, "Standard Annotation
// Scripting Syntax"): a technique's Script runs its commands in order and only `Pass=` runs passes;
// a technique without a Script runs its passes in declaration order; a pass without a Script
// draws (Draw=Geometry), a pass Script without Draw draws nothing.  RenderColorTarget<n>=T binds
// T to slot n (the empty value: the back buffer); RenderDepthStencilTarget=D binds D (empty: the
// host's depth buffer).  "IDirect3DDevice9::SetRenderTarget": "setting a new render target will
// cause the viewport to be set to the full size of the new render target".  ClearSet* set the
// values Clear=Color<n> / Depth / Stencil clear with.  LoopByCount=P repeats up to LoopEnd P times
// (a bool counts 1 or 0); LoopGetIndex=P writes the iteration number, from 0, into P.
// ViewportRatio sizes a target relative to the viewport (Size here), Dimensions absolutely.
// "ID3DXEffect::Begin" / "End": the effect saves the device state when a technique begins and
// restores it when it ends; a pass sets the states it names, so the others keep what the previous
// pass set.
#include "states.fxh"

float4 Dest = {0.25, 0.5, 0.125, 0.25};
float4 ColA = {0.5, 0.25, 0.75, 0.875};
float4 ColB = {0.125, 0.375, 0.625, 0.5};
float DepthQuarter = 0.25;
int Count = 3;
int Four = 4;
int Zero = 0;
int Two = 2;
bool Once = true;
float Index = -1;

texture Half : RENDERCOLORTARGET < float2 ViewportRatio = {0.5, 0.5}; string Format = "A32B32G32R32F"; >;
texture Fixed : RENDERCOLORTARGET < int2 Dimensions = {3, 2}; string Format = "A32B32G32R32F"; >;
texture T0 : RENDERCOLORTARGET < int2 Dimensions = {1, 1}; string Format = "A32B32G32R32F"; >;
texture T1 : RENDERCOLORTARGET < int2 Dimensions = {1, 1}; string Format = "A32B32G32R32F"; >;
texture D : RENDERDEPTHSTENCILTARGET < int2 Dimensions = {1, 1}; string Format = "D24S8"; >;
sampler2D T0Sampler = sampler_state { Texture = <T0>; MinFilter = Point; MagFilter = Point; MipFilter = None; };

#define COL_A float4(0.5, 0.25, 0.75, 0.875)
#define COL_B float4(0.125, 0.375, 0.625, 0.5)
#define ADD ZEnable = false; AlphaBlendEnable = true; SrcBlend = One; DestBlend = One

float4 Twice(StatesV i) : COLOR { return tex2D(T0Sampler, float2(0.5, 0.5)) * 2; }
float4 WithIndex(StatesV i) : COLOR { return float4(1, Index, Index * Index, 0); }

// ---- clears and targets

technique ClearSetColor < float4 Expected = {0.5, 0.25, 0.75, 0.875}; string Script = "ClearSetColor=ColA; Clear=Color;"; > { }

// a 2x2 target for a 4x4 viewport: its pixel (1, 1) has the uv (0.75, 0.75) of a 2x2 draw
technique ViewportRatio < float4 Expected_Half = {0.75, 0.75, 0, 1}; int2 Size = {4, 4}; int2 Pixel = {1, 1};
    string Script = "RenderColorTarget0=Half; ClearSetColor=Black; Clear=Color; Pass=P;"; >
{ pass P { VertexShader = compile vs_3_0 QuadAt(0.5, 1); PixelShader = compile ps_3_0 UV(); ZEnable = false; } }

technique Dimensions < float4 Expected_Fixed = {0.833333333, 0.75, 0, 1}; int2 Pixel = {2, 1};
    string Script = "RenderColorTarget0=Fixed; ClearSetColor=Black; Clear=Color; Pass=P;"; >
{ pass P { VertexShader = compile vs_3_0 QuadAt(0.5, 1); PixelShader = compile ps_3_0 UV(); ZEnable = false; } }

technique MultipleRenderTargets < float4 Expected_T0 = {0.5, 0.25, 0.75, 0.875}; float4 Expected_T1 = {0.125, 0.375, 0.625, 0.5};
    string Script = "RenderColorTarget0=T0; RenderColorTarget1=T1; ClearSetColor=Black; Clear=Color0; Clear=Color1; Pass=P;"; >
{ pass P { VertexShader = compile vs_3_0 QuadAt(0.5, 1); PixelShader = compile ps_3_0 FlatTwo(COL_A, COL_B); ZEnable = false; } }

technique ClearColorSlots < float4 Expected_T0 = {0.5, 0.25, 0.75, 0.875}; float4 Expected_T1 = {0.125, 0.375, 0.625, 0.5};
    string Script = "RenderColorTarget0=T0; RenderColorTarget1=T1; ClearSetColor=ColA; Clear=Color0; ClearSetColor=ColB; Clear=Color1;"; >
{ }

// W draws A into T0; back on the back buffer, R draws twice what it samples from T0
technique BackToTheBackBuffer < float4 Expected = {1, 0.5, 1.5, 1.75}; float4 Expected_T0 = {0.5, 0.25, 0.75, 0.875};
    string Script = CLEAR(Dest) "RenderColorTarget0=T0; Clear=Color; Pass=W; RenderColorTarget0=; Pass=R;"; >
{
    pass W { DRAW(0.5, COL_A); ZEnable = false; }
    pass R { VertexShader = compile vs_3_0 QuadAt(0.5, 1); PixelShader = compile ps_3_0 Twice(); ZEnable = false; }
}

technique DepthTarget < float Expected_D = 0.375;
    string Script = "RenderColorTarget0=T0; RenderDepthStencilTarget=D; ClearSetDepth=DepthOne; Clear=Depth; Pass=P;"; >
{ pass P { DRAW(0.375, COL_A); } }

technique ClearSetDepth < float Expected_D = 0.25;
    string Script = "RenderColorTarget0=T0; RenderDepthStencilTarget=D; ClearSetDepth=DepthQuarter; Clear=Depth;"; >
{ }

// T0's depth target holds 0.25, so a draw at 0.5 fails LessEqual
technique DepthTargetIsTested < float4 Expected_T0 = {0.25, 0.5, 0.125, 0.25};
    string Script = "RenderColorTarget0=T0; RenderDepthStencilTarget=D; ClearSetColor=Dest; ClearSetDepth=DepthQuarter; Clear=Color; Clear=Depth; Pass=P;"; >
{ pass P { DRAW(0.5, COL_A); } }

// back to the host's depth buffer, cleared to 1: the draw at 0.5 passes
technique EmptyDepthTargetIsTheHosts < float4 Expected = {0.5, 0.25, 0.75, 0.875};
    string Script = CLEAR(Dest) "RenderDepthStencilTarget=D; ClearSetDepth=DepthQuarter; Clear=Depth; RenderDepthStencilTarget=; Pass=P;"; >
{ pass P { DRAW(0.5, COL_A); } }

// command names and keyword values are case-insensitive; RenderColorTarget without a digit is slot 0
technique ScriptIsCaseInsensitive < float4 Expected_T0 = {0.5, 0.25, 0.75, 0.875};
    string Script = "rendercolortarget=T0; CLEARSETCOLOR=Black; clear=COLOR; pass=P;"; >
{ pass P < string Script = "draw=buffer;"; > { DRAW(0.5, COL_A); ZEnable = false; } }

// ---- loops

technique LoopByCount < float4 Expected = {0.375, 0.375, 0.375, 0.375}; string Script = CLEAR(Black) "LoopByCount=Count; Pass=P; LoopEnd;"; >
{ pass P { DRAW(0.5, float4(0.125, 0.125, 0.125, 0.125)); ADD; } }

technique LoopGetIndex < float4 Expected = {4, 6, 14, 0}; string Script = CLEAR(Black) "LoopByCount=Four; LoopGetIndex=Index; Pass=P; LoopEnd;"; >
{ pass P { VertexShader = compile vs_3_0 QuadAt(0.5, 1); PixelShader = compile ps_3_0 WithIndex(); ADD; } }

technique LoopByCountZero < float4 Expected = {0, 0, 0, 0}; string Script = CLEAR(Black) "LoopByCount=Zero; Pass=P; LoopEnd;"; >
{ pass P { DRAW(0.5, float4(0.125, 0.125, 0.125, 0.125)); ADD; } }

technique NestedLoops < float4 Expected = {0.75, 0.75, 0.75, 0.75};
    string Script = CLEAR(Black) "LoopByCount=Two; LoopByCount=Count; Pass=P; LoopEnd; LoopEnd;"; >
{ pass P { DRAW(0.5, float4(0.125, 0.125, 0.125, 0.125)); ADD; } }

technique LoopByCountBool < float4 Expected = {0.125, 0.125, 0.125, 0.125}; string Script = CLEAR(Black) "LoopByCount=Once; Pass=P; LoopEnd;"; >
{ pass P { DRAW(0.5, float4(0.125, 0.125, 0.125, 0.125)); ADD; } }

// ---- passes

// the script's order, not the declaration's; pass C is not listed and does not run
technique PassOrderIsTheScripts < float4 Expected = {1, 0, 0, 1}; string Script = CLEAR(Dest) "Pass=B; Pass=A;"; >
{
    pass A { DRAW(0.5, float4(1, 0, 0, 1)); ZEnable = false; }
    pass B { DRAW(0.5, float4(0, 1, 0, 1)); ZEnable = false; }
    pass C { DRAW(0.5, float4(0, 0, 1, 1)); ZEnable = false; }
}

technique NoScriptRunsPassesInOrder < float4 Expected = {0, 1, 0, 1}; >
{
    pass A { DRAW(0.5, float4(1, 0, 0, 1)); ZEnable = false; }
    pass B { DRAW(0.5, float4(0, 1, 0, 1)); ZEnable = false; }
}

technique PassScriptWithoutDrawDrawsNothing < float4 Expected = {0.25, 0.5, 0.125, 0.25}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P < string Script = "RenderColorTarget0=;"; > { DRAW(0.5, COL_A); ZEnable = false; } }

technique DrawBufferInAPassScript < float4 Expected = {0.5, 0.25, 0.75, 0.875}; int2 Size = {3, 2}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P < string Script = "Draw=Buffer;"; > { DRAW(0.5, COL_A); ZEnable = false; } }

// pass B names no blend state: A's additive blending is still set (Dest + 2 * 0.125)
technique StatesPersistIntoTheNextPass < float4 Expected = {0.5, 0.75, 0.375, 0.5}; string Script = CLEAR(Dest) "Pass=A; Pass=B;";
    string XFail = "a deliberate departure: the runtime starts every pass from Direct3D's default states (issue 5: nothing leaks from one pass into the next), so pass A's AlphaBlendEnable/SrcBlend/DestBlend do not carry into pass B as D3DX's state model has them do"; >
{
    pass A { DRAW(0.5, float4(0.125, 0.125, 0.125, 0.125)); ADD; }
    pass B { DRAW(0.5, float4(0.125, 0.125, 0.125, 0.125)); ZEnable = false; }
}
