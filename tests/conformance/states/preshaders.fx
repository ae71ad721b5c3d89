// A compile argument that is an expression of parameters (FX Composer's MoBlur and SpinBlur
// write `compile vs_2_0 spinVS(passnumber / (npasses - 1.0))`): the effect evaluates it before
// each draw (a preshader), so a LoopGetIndex that changes the parameter changes the argument.
// fxc computes it in the shader, from the same parameters, on every draw.
#include "states.fxh"

int Four = 4;
float Index = -1;

float4 Scaled(uniform float k) : COLOR { return float4(1, k, k * k, 0); }

// Index * 2 = 0, 2, 4, 6: (4, 12, 56)
technique CompileArgumentExpression < float4 Expected = {4, 12, 56, 0}; string Script = CLEAR(Black) "LoopByCount=Four; LoopGetIndex=Index; Pass=P; LoopEnd;";
>
{ pass P { VertexShader = compile vs_3_0 QuadAt(0.5, 1); PixelShader = compile ps_3_0 Scaled(Index * 2); ZEnable = false;
           AlphaBlendEnable = true; SrcBlend = One; DestBlend = One; } }
