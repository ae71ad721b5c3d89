// Assignment operators, compound assignment (also on vectors and through swizzles), prefix and
// postfix ++ / -- (Microsoft, "Operators": as in C, per component on vectors).
#include "../conformance.fxh"

float4 P = {1, 2, 3, 4};
int4 I = {5, -3, 10, 7};

float4 CompoundArithmetic() : COLOR { float4 a = P; a += 1; a *= 2; a -= P; a /= 2; return a; }
technique CompoundArithmetic < float4 Expected = {1.5, 2, 2.5, 3}; > { pass { PS3(CompoundArithmetic); } }

float4 CompoundVector() : COLOR { float4 a = P; a += P.wzyx; a *= float4(1, 0.5, 2, 0); return a; }
technique CompoundVector < float4 Expected = {5, 2.5, 10, 0}; > { pass { PS3(CompoundVector); } }

float4 CompoundModulo() : SV_Target { int4 a = I; a %= 4; int4 b = I; b /= 2; return float4(a.xy, b.xy); }
technique CompoundModulo < float4 Expected = {1, -3, 2, -1}; > { pass { PS4(CompoundModulo); } }

float4 CompoundBitwise() : SV_Target { int4 a = I; a &= 6; int4 b = I; b |= 8; int c = I.z; c ^= 3; c <<= 2; int d = I.x; d >>= 1; return float4(a.x, b.y, c, d); }
technique CompoundBitwise < float4 Expected = {4, -3, 36, 2}; > { pass { PS4(CompoundBitwise); } }

float4 CompoundThroughSwizzle() : COLOR { float4 a = P; a.xz += 10; a.wy *= float2(2, 3); return a; }
technique CompoundThroughSwizzle < float4 Expected = {11, 6, 13, 8}; > { pass { PS3(CompoundThroughSwizzle); } }

float4 PrefixIncrement() : COLOR { float a = P.x; float b = ++a; float c = --a; float d = ++a + 1; return float4(a, b, c, d); }
technique PrefixIncrement < float4 Expected = {2, 2, 1, 3}; > { pass { PS3(PrefixIncrement); } }

float4 PostfixIncrement() : COLOR { float a = P.y; float b = a++; float c = a--; float d = a++ * 10; return float4(a, b, c, d); }
technique PostfixIncrement < float4 Expected = {3, 2, 3, 20}; > { pass { PS3(PostfixIncrement); } }

float4 IncrementVector() : COLOR { float4 a = P; a++; float4 b = a--; --a; return a + b * 10; }
technique IncrementVector < float4 Expected = {20, 31, 42, 53}; > { pass { PS3(IncrementVector); } }

float4 IncrementInt() : SV_Target { int i = I.y; i++; ++i; int j = i--; int k = i; int l = --i; return float4(k, j, l, i); }
technique IncrementInt < float4 Expected = {-2, -1, -3, -3}; > { pass { PS4(IncrementInt); } }

float4 IncrementComponent() : COLOR { float4 a = P; a.y++; ++a.w; a.x--; return a; }
technique IncrementComponent < float4 Expected = {0, 3, 3, 5}; > { pass { PS3(IncrementComponent); } }

float4 ChainedAssignment() : COLOR { float a, b, c; a = b = c = P.z; return float4(a, b, c, a + b + c); }
technique ChainedAssignment < float4 Expected = {3, 3, 3, 9}; > { pass { PS3(ChainedAssignment); } }

float4 AssignmentValue() : COLOR { float a; float b = (a = P.w) * 2; float c = 1; float d = (c += 4); return float4(a, b, c, d); }
technique AssignmentValue < float4 Expected = {4, 8, 5, 5}; > { pass { PS3(AssignmentValue); } }

float4 CommaOperator() : COLOR { float a = 1; float b = (a += 1, a * 3); return float4(a, b, 0, 0); }
technique CommaOperator < float4 Expected = {2, 6, 0, 0}; > { pass { PS3(CommaOperator); } }

float4 FloatOperators() : COLOR { float4 a = P; return float4(a.x / a.w, -a.y, a.z * a.z - a.w, +a.x); }
technique FloatOperators < float4 Expected = {0.25, -2, 5, 1}; > { pass { PS3(FloatOperators); } }
