// Passes without a vertex shader: Direct3D 9's fixed-function vertex processing, which fxc
// compiles as a vertex shader of its own (fxc/lower/fixed_function.py), unlit.
// Microsoft, "Transforms (Direct3D 9)" and "World / View / Projection Transform (Direct3D 9)":
// the fixed-function pipeline takes a vertex's position through the world, the view and the
// projection transform, in that order, as row vectors (v' = v * World * View * Projection), set by
// the effect states WorldTransform[0], ViewTransform and ProjectionTransform.  With Lighting =
// FALSE the vertex colours are not computed ("D3DRS_LIGHTING ... FALSE disables lighting"); a
// vertex without colours gives the pixel shader diffuse opaque white and specular 0.  Texture
// coordinates pass through with TexCoordIndex at its default (stage n reads coordinate set n).
// The quad mesh is the runtime's full-screen quad: POSITION in clip space, TEXCOORD0 (0,0) at the
// top-left, and no COLOR0/COLOR1 streams.
#include "states.fxh"

float4 Dest = {0.25, 0.5, 0.125, 0.25};
float4x4 Identity = {1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1};
float4x4 ScaleHalfX = {0.5, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1};
float4x4 RightByHalf = {1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0.5, 0, 0, 1};
float4x4 RightByTwo = {1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  2, 0, 0, 1};
static const float4x4 ConstIdentity = {1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1};

float4 Diffuse(float4 c : COLOR0) : COLOR0 { return c; }
float4 SpecularPlus(float4 c : COLOR1) : COLOR0 { return c + float4(0.25, 0.5, 0.75, 0.125); }
float4 Coords(float2 uv : TEXCOORD0) : COLOR0 { return float4(uv, 0.5, 1); }
float4 Src() : COLOR0 { return float4(0.5, 0.25, 0.75, 0.875); }

#define UNLIT Lighting = FALSE; ZEnable = false; CullMode = None
#define IDENTITY WorldTransform[0] = <Identity>; ViewTransform = <Identity>; ProjectionTransform = (ConstIdentity)
#define RUN string Script = CLEAR(Dest) "Pass=P;"

technique DiffuseDefaultsToOpaqueWhite < float4 Expected = {1, 1, 1, 1}; RUN; >
{ pass P { UNLIT; IDENTITY; PixelShader = compile ps_2_0 Diffuse(); } }
technique SpecularDefaultsToZero < float4 Expected = {0.25, 0.5, 0.75, 0.125}; RUN; >
{ pass P { UNLIT; IDENTITY; PixelShader = compile ps_2_0 SpecularPlus(); } }
technique TexcoordPassesThrough < int2 Size = {4, 4}; int2 Pixel = {1, 2}; float4 Expected = {0.375, 0.625, 0.5, 1}; RUN; >
{ pass P { UNLIT; IDENTITY; PixelShader = compile ps_2_0 Coords(); } }

// World x View: the quad scaled to half its width, then moved right by half: x' = 0.5 x + 0.5
// covers the right half of the target (the other order, (x + 0.5) * 0.5, would cover -0.25..0.75)
#define MOVED UNLIT; WorldTransform[0] = <ScaleHalfX>; ViewTransform = <RightByHalf>; ProjectionTransform = <Identity>
technique WorldThenViewDrawsTheRightEdge < int2 Size = {8, 1}; int2 Pixel = {7, 0}; float4 Expected = {0.5, 0.25, 0.75, 0.875}; RUN; >
{ pass P { MOVED; PixelShader = compile ps_2_0 Src(); } }
technique WorldThenViewLeavesTheMiddleLeft < int2 Size = {8, 1}; int2 Pixel = {3, 0}; float4 Expected = {0.25, 0.5, 0.125, 0.25}; RUN; >
{ pass P { MOVED; PixelShader = compile ps_2_0 Src(); } }
technique ProjectionMovesTheQuadAway < float4 Expected = {0.25, 0.5, 0.125, 0.25}; RUN; >
{ pass P { UNLIT; WorldTransform[0] = <Identity>; ViewTransform = <Identity>; ProjectionTransform = <RightByTwo>;
           PixelShader = compile ps_2_0 Src(); } }
