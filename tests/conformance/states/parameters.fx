// States and shader arguments taken from effect parameters.  Microsoft, "Effect States
// (Direct3D 9)" / STATES.md §6: the value of a state assignment is an expression, which may name
// a parameter (`AlphaBlendEnable = <UseBlend>;`, `StencilRef = (Ref);`); the effect evaluates it
// with the parameter's current value when the pass begins.  `compile ps_3_0 F(P)` binds F's
// uniform argument to parameter P, so a LoopGetIndex that writes P changes every draw.
#include "states.fxh"

float4 Dest = {0.25, 0.5, 0.125, 0.25};
bool NoBlend = false;
int Ref = 7;
int Four = 4;
float Index = -1;

float4 Scaled(uniform float k) : COLOR { return float4(1, k, k * k, 0); }

technique BoolStateFromParameter < float4 Expected = {0.5, 0.5, 0.5, 0.5}; string Script = CLEAR(Dest) "Pass=P;"; >
{ pass P { DRAW(0.5, float4(0.5, 0.5, 0.5, 0.5)); ZEnable = false; AlphaBlendEnable = <NoBlend>; SrcBlend = One; DestBlend = One; } }

technique IntStateFromParameter < float Expected = 7; string Script = CLEAR(Black) "Pass=Op;" READ_PASSES; >
{ pass Op { DRAW(0.5, float4(0, 0, 0, 0)); ZEnable = false; StencilEnable = true; StencilPass = Replace; StencilRef = (Ref); } READ_STENCIL }

// four draws with Index = 0, 1, 2, 3 added up: (4, 0 + 1 + 2 + 3, 0 + 1 + 4 + 9)
technique CompileArgumentFromLoopIndex < float4 Expected = {4, 6, 14, 0}; string Script = CLEAR(Black) "LoopByCount=Four; LoopGetIndex=Index; Pass=P; LoopEnd;"; >
{ pass P { VertexShader = compile vs_3_0 QuadAt(0.5, 1); PixelShader = compile ps_3_0 Scaled(Index); ZEnable = false;
           AlphaBlendEnable = true; SrcBlend = One; DestBlend = One; } }
