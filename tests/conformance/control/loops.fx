// Loops and branches: for, while, do-while, break, continue, nested loops, [unroll] / [loop]
// attributes, loops with a run-time bound, if / else chains.  Microsoft, "Flow-Control": as in C.
#include "../conformance.fxh"

float4 V = {1, 2, 3, 4};
int N = 5;
float One = 1;

float4 ForLoop() : COLOR { float s = 0; for (int i = 0; i < 4; i++) s += V[i]; return float4(s, 0, 0, 0); }
technique ForLoop < float4 Expected = {10, 0, 0, 0}; > { pass { PS3(ForLoop); } }

float4 ForLoopRuntimeBound() : SV_Target { int s = 0; for (int i = 1; i <= N; i++) s += i * i; return float4(s, 0, 0, 0); }
technique ForLoopRuntimeBound < float4 Expected = {55, 0, 0, 0}; > { pass { PS4(ForLoopRuntimeBound); } }

float4 WhileLoop() : COLOR { float x = One; int n = 0; while (x < 100) { x *= 3; n++; } return float4(x, n, 0, 0); }
technique WhileLoop < float4 Expected = {243, 5, 0, 0}; > { pass { PS3(WhileLoop); } }

float4 DoWhileRunsOnce() : COLOR { float x = 10 * One; int n = 0; do { x += 1; n++; } while (x < 5); return float4(x, n, 0, 0); }
technique DoWhileRunsOnce < float4 Expected = {11, 1, 0, 0}; > { pass { PS3(DoWhileRunsOnce); } }

float4 Break() : COLOR { int i; float s = 0; for (i = 0; i < 10; i++) { if (i == 3) break; s += 1; } return float4(i, s, 0, 0); }
technique Break < float4 Expected = {3, 3, 0, 0}; > { pass { PS3(Break); } }

float4 Continue() : COLOR { float s = 0; for (int i = 0; i < 6; i++) { if (i % 2 == 1) continue; s += i; } return float4(s, 0, 0, 0); }
technique Continue < float4 Expected = {6, 0, 0, 0}; > { pass { PS3(Continue); } }

float4 ContinueInWhile() : SV_Target { int i = 0; int s = 0; while (i < 10) { i++; if (i > 3 && i < 8) continue; s += i; } return float4(s, i, 0, 0); }
technique ContinueInWhile < float4 Expected = {33, 10, 0, 0}; > { pass { PS4(ContinueInWhile); } }

float4 NestedLoopsBreakInner() : COLOR { float s = 0; for (int i = 0; i < 3; i++) { for (int j = 0; j < 3; j++) { if (j > i) break; s += 1; } } return float4(s, 0, 0, 0); }
technique NestedLoopsBreakInner < float4 Expected = {6, 0, 0, 0}; > { pass { PS3(NestedLoopsBreakInner); } }

float4 LoopCounterAfterLoop() : COLOR { int i; for (i = 0; i < 7; i += 2) { } return float4(i, 0, 0, 0); }
technique LoopCounterAfterLoop < float4 Expected = {8, 0, 0, 0}; > { pass { PS3(LoopCounterAfterLoop); } }

float4 CountDown() : COLOR { float s = 0; for (int i = 3; i >= 0; i--) s = s * 10 + V[i]; return float4(s, 0, 0, 0); }
technique CountDown < float4 Expected = {4321, 0, 0, 0}; > { pass { PS3(CountDown); } }

float4 UnrollAttribute() : COLOR { float s = 0; [unroll] for (int i = 0; i < 4; i++) s += V[i] * i; return float4(s, 0, 0, 0); }
technique UnrollAttribute < float4 Expected = {20, 0, 0, 0}; > { pass { PS3(UnrollAttribute); } }

float4 LoopAttribute() : SV_Target { float s = 0; [loop] for (int i = 0; i < N; i++) s += 0.5; return float4(s, 0, 0, 0); }
technique LoopAttribute < float4 Expected = {2.5, 0, 0, 0}; > { pass { PS4(LoopAttribute); } }

float4 ReturnFromLoop() : COLOR { for (int i = 0; i < 4; i++) { if (V[i] > 2.5) return float4(i, V[i], 0, 0); } return -1; }
technique ReturnFromLoop < float4 Expected = {2, 3, 0, 0}; > { pass { PS3(ReturnFromLoop); } }

float4 IfElseChain() : COLOR { float4 r; [unroll] for (int i = 0; i < 4; i++) { if (V[i] < 2) r[i] = 10; else if (V[i] < 4) r[i] = 20; else r[i] = 30; } return r; }
technique IfElseChain < float4 Expected = {10, 20, 20, 30}; > { pass { PS3(IfElseChain); } }

float4 BranchAttributes() : COLOR { float r = 0; [branch] if (V.x > 0) r = 1; [flatten] if (V.y > 5) r += 10; else r += 2; return float4(r, 0, 0, 0); }
technique BranchAttributes < float4 Expected = {3, 0, 0, 0}; > { pass { PS3(BranchAttributes); } }

float4 LoopScopeLegacy() : COLOR { float s = 0; for (int i = 0; i < 2; i++) s += 1; for (i = 5; i < 7; i++) s += 10; return float4(s, i, 0, 0); }
technique LoopScopeLegacy < float4 Expected = {22, 7, 0, 0}; > { pass { PS3(LoopScopeLegacy); } }

float4 DoWhileBreak() : SV_Target { int i = 0; do { i++; if (i == 4) break; } while (true); return float4(i, 0, 0, 0); }
technique DoWhileBreak < float4 Expected = {4, 0, 0, 0}; > { pass { PS4(DoWhileBreak); } }

float4 FloatLoopCounter() : COLOR { float s = 0; for (float t = 0; t < 1; t += 0.25) s += t; return float4(s, 0, 0, 0); }
technique FloatLoopCounter < float4 Expected = {1.5, 0, 0, 0}; > { pass { PS3(FloatLoopCounter); } }
