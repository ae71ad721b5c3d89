// discard and clip: a discarded pixel leaves the render target as it was cleared (here to
// (0.25, 0.5, 0.75, 1)).  Microsoft: clip(x) — "Discards the current pixel if the specified
// value is less than zero"; for a vector, if any component is less than zero.
#include "../conformance.fxh"

float4 V = {1, -2, 3, 4};
float Zero = 0;

float4 DiscardLeavesClearColour() : COLOR { if (V.x > 0) discard; return float4(9, 9, 9, 9); }
technique DiscardLeavesClearColour < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected = {0.25, 0.5, 0.75, 1}; > { pass { PS3(DiscardLeavesClearColour); } }

float4 DiscardNotTaken() : COLOR { if (V.x < 0) discard; return float4(1, 2, 3, 4); }
technique DiscardNotTaken < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected = {1, 2, 3, 4}; > { pass { PS3(DiscardNotTaken); } }

float4 ClipNegative() : COLOR { clip(V.y); return float4(9, 9, 9, 9); }
technique ClipNegative < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected = {0.25, 0.5, 0.75, 1}; > { pass { PS3(ClipNegative); } }

float4 ClipZeroKeeps() : COLOR { clip(Zero); clip(-Zero); return float4(1, 1, 1, 1); }
technique ClipZeroKeeps < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected = {1, 1, 1, 1}; > { pass { PS3(ClipZeroKeeps); } }

float4 ClipVectorAnyNegative() : COLOR { clip(V); return float4(9, 9, 9, 9); }
technique ClipVectorAnyNegative < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected = {0.25, 0.5, 0.75, 1}; > { pass { PS3(ClipVectorAnyNegative); } }

float4 ClipVectorAllPositive() : COLOR { clip(V.xzw); return float4(2, 2, 2, 2); }
technique ClipVectorAllPositive < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected = {2, 2, 2, 2}; > { pass { PS3(ClipVectorAllPositive); } }

float4 ClipPerPixel(float2 uv : TEXCOORD0) : COLOR { clip(uv.x - 0.5); return float4(uv, 0, 1); }
technique ClipPerPixelLeftHalf < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected = {0.25, 0.5, 0.75, 1}; int2 Size = {4, 1}; int2 Pixel = {1, 0}; > { pass { PS3(ClipPerPixel); } }
technique ClipPerPixelRightHalf < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected = {0.625, 0.5, 0, 1}; int2 Size = {4, 1}; int2 Pixel = {2, 0}; > { pass { PS3(ClipPerPixel); } }

float4 DiscardInLoop() : COLOR { for (int i = 0; i < 4; i++) { if (V[i] < 0) discard; } return float4(9, 9, 9, 9); }
technique DiscardInLoop < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected = {0.25, 0.5, 0.75, 1}; > { pass { PS3(DiscardInLoop); } }

void Reject(float x) { if (x < 0) discard; }
float4 DiscardInFunction() : COLOR { Reject(V.y); return float4(9, 9, 9, 9); }
technique DiscardInFunction < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected = {0.25, 0.5, 0.75, 1}; > { pass { PS3(DiscardInFunction); } }

struct Two { float4 a : SV_Target0; float4 b : SV_Target1; };
Two DiscardAllTargets() { Two o; o.a = 9; o.b = 9; clip(V.y); return o; }
technique DiscardAllTargets < float4 Clear = {0.25, 0.5, 0.75, 1}; float4 Expected0 = {0.25, 0.5, 0.75, 1}; float4 Expected1 = {0.25, 0.5, 0.75, 1}; > { pass { PS4(DiscardAllTargets); } }

float4 DiscardKeepsDepth() : SV_Target { clip(V.y); return 9; }
technique DiscardKeepsDepth < float4 Clear = {0.25, 0.5, 0.75, 1}; float ExpectedDepth = 1; > { pass { PS4(DiscardKeepsDepth); } }
