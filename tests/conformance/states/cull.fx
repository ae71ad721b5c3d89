// Culling.  Microsoft, "D3DCULL": CullMode NONE 1 ("do not cull back faces"), CW 2 ("cull back
// faces with clockwise vertices"), CCW 3 (counter-clockwise, the D3D9 default), by the triangle's
// winding on screen; so Direct3D 9's front faces are clockwise.  D3D10_RASTERIZER_DESC: CullMode
// NONE / FRONT / BACK (default BACK), FrontCounterClockwise (default FALSE: "a triangle will be
// considered front-facing if its vertices are clockwise on the render target").
// The back buffer is cleared to Dest; the quad draws Src when it is not culled.
#include "states.fxh"

float4 Dest = {0.25, 0.5, 0.125, 0.25};
#define SRC float4(0.5, 0.25, 0.75, 0.875)
#define DRAWN Expected = {0.5, 0.25, 0.75, 0.875}; string Script = CLEAR(Dest) "Pass=P;"
#define CULLED Expected = {0.25, 0.5, 0.125, 0.25}; string Script = CLEAR(Dest) "Pass=P;"

technique NoneDrawsClockwise < float4 DRAWN; > { pass P { DRAW(0.5, SRC); ZEnable = false; CullMode = None; } }
technique NoneDrawsCounterClockwise < float4 DRAWN; > { pass P { DRAW_BACK(0.5, SRC); ZEnable = false; CullMode = None; } }
technique CWCullsClockwise < float4 CULLED; > { pass P { DRAW(0.5, SRC); ZEnable = false; CullMode = CW; } }
technique CWDrawsCounterClockwise < float4 DRAWN; > { pass P { DRAW_BACK(0.5, SRC); ZEnable = false; CullMode = CW; } }
technique CCWDrawsClockwise < float4 DRAWN; > { pass P { DRAW(0.5, SRC); ZEnable = false; CullMode = CCW; } }
technique CCWCullsCounterClockwise < float4 CULLED; > { pass P { DRAW_BACK(0.5, SRC); ZEnable = false; CullMode = CCW; } }
technique DefaultCullsCounterClockwise < float4 CULLED; > { pass P { DRAW_BACK(0.5, SRC); ZEnable = false; } }

RasterizerState Front { CullMode = FRONT; };
RasterizerState NoCull { CullMode = NONE; };
RasterizerState BackCCW { CullMode = BACK; FrontCounterClockwise = TRUE; };
DepthStencilState NoDepth { DepthEnable = FALSE; };

technique10 D3D10DefaultCullsCounterClockwise < float4 CULLED; >
{ pass P { DRAW10_BACK(0.5, SRC); SetDepthStencilState(NoDepth, 0); } }
technique10 D3D10FrontCullsClockwise < float4 CULLED; >
{ pass P { DRAW10(0.5, SRC); SetDepthStencilState(NoDepth, 0); SetRasterizerState(Front); } }
technique10 D3D10FrontDrawsCounterClockwise < float4 DRAWN; >
{ pass P { DRAW10_BACK(0.5, SRC); SetDepthStencilState(NoDepth, 0); SetRasterizerState(Front); } }
technique10 D3D10NoneDrawsCounterClockwise < float4 DRAWN; >
{ pass P { DRAW10_BACK(0.5, SRC); SetDepthStencilState(NoDepth, 0); SetRasterizerState(NoCull); } }
technique10 D3D10FrontCounterClockwiseCullsClockwise < float4 CULLED; >
{ pass P { DRAW10(0.5, SRC); SetDepthStencilState(NoDepth, 0); SetRasterizerState(BackCCW); } }
technique10 D3D10FrontCounterClockwiseDrawsCounterClockwise < float4 DRAWN; >
{ pass P { DRAW10_BACK(0.5, SRC); SetDepthStencilState(NoDepth, 0); SetRasterizerState(BackCCW); } }
