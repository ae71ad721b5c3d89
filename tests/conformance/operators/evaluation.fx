// HLSL never short-circuits (Microsoft, "Operators (HLSL)": "Unlike short-circuit evaluation of &&,
// ||, and ?: in C, HLSL expressions never short-circuit an evaluation because they are vector
// operations. All sides of the expression are always evaluated."), which shows when an operand
// has a side effect.  GLSL's && || ?: skip one; fxc evaluates both sides where one has effects.
#include "../conformance.fxh"

float One = 1;

bool Bump(inout int n) { n = n + 1; return true; }

float4 AndEvaluatesBoth() : COLOR { int n = 0; bool b = (One > 2) && Bump(n); return float4(n, b, 0, 1); }
technique AndEvaluatesBoth < float4 Expected = {1, 0, 0, 1}; > { pass { PS3(AndEvaluatesBoth); } }

float4 OrEvaluatesBoth() : COLOR { int n = 0; bool b = (One < 2) || Bump(n); return float4(n, b, 0, 1); }
technique OrEvaluatesBoth < float4 Expected = {1, 1, 0, 1}; > { pass { PS3(OrEvaluatesBoth); } }

float4 ConditionalEvaluatesBoth() : COLOR { int n = 0, m = 0; float x = One > 0 ? Bump(n) : Bump(m); return float4(n, m, x, 1); }
technique ConditionalEvaluatesBoth < float4 Expected = {1, 1, 1, 1}; > { pass { PS3(ConditionalEvaluatesBoth); } }

float4 ConditionalAssignsBoth() : COLOR { float a = 0, b = 0; float x = One > 0 ? (a = 2) : (b = 3); return float4(a, b, x, 1); }
technique ConditionalAssignsBoth < float4 Expected = {2, 3, 2, 1}; > { pass { PS3(ConditionalAssignsBoth); } }
