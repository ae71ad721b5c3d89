// Integer arithmetic (ps_4_0, where int and uint are 32-bit integers).
// Microsoft, "Operators" (HLSL): "/" and "%" as in C; "the % operator ... both sides must have
// the same sign" for floats.  For integers with mixed signs Direct3D 10 compilers give C's
// truncating quotient and a remainder with the dividend's sign (DESIGN.md's convention).
#include "../conformance.fxh"

int4 A = {-7, 7, -7, 7};
int4 B = {2, 2, -2, -2};
int4 C = {-1, 0, 5, -9};
int4 D = {2, 3, -5, 4};
uint4 U = {7, 4294967295, 100, 0};
uint4 V = {2, 2, 7, 5};
int Minus1 = -1;
int Seven = 7;

float4 DivideNegative() : SV_Target { return A / B; }
technique DivideNegative < float4 Expected = {-3, 3, 3, -3}; > { pass { PS4(DivideNegative); } }

float4 ModuloNegative() : SV_Target { return A % B; }
technique ModuloNegative < float4 Expected = {-1, 1, -1, 1}; > { pass { PS4(ModuloNegative); } }

float4 DivideTruncatesTowardZero() : SV_Target { return C / D; }
technique DivideTruncatesTowardZero < float4 Expected = {0, 0, -1, -2}; > { pass { PS4(DivideTruncatesTowardZero); } }

float4 ModuloSignOfDividend() : SV_Target { return C % D; }
technique ModuloSignOfDividend < float4 Expected = {-1, 0, 0, -1}; > { pass { PS4(ModuloSignOfDividend); } }

float4 DivModIdentity() : SV_Target { int4 q = A / B; int4 r = A % B; return q * B + r; }
technique DivModIdentity < float4 Expected = {-7, 7, -7, 7}; > { pass { PS4(DivModIdentity); } }

float4 ScalarDivide() : SV_Target { return float4(Minus1 / 2, Minus1 % 2, Seven / -7, -Seven % 3); }
technique ScalarDivide < float4 Expected = {0, -1, -1, -1}; > { pass { PS4(ScalarDivide); } }

float4 UnsignedDivide() : SV_Target { uint4 q = U / V; return float4(q.x, q.y >> 16, q.y & 0xFFFF, q.z); }
technique UnsignedDivide < float4 Expected = {3, 32767, 65535, 14}; > { pass { PS4(UnsignedDivide); } }

float4 UnsignedModulo() : SV_Target { return U % V; }
technique UnsignedModulo < float4 Expected = {1, 1, 2, 0}; > { pass { PS4(UnsignedModulo); } }

float4 MixedSignedUnsigned() : SV_Target { uint q = Minus1 / 2u; return float4(q >> 16, q & 0xFFFF, (Minus1 + 0u) >> 31, 0); }
technique MixedSignedUnsigned < float4 Expected = {32767, 65535, 1, 0}; > { pass { PS4(MixedSignedUnsigned); } }

float4 Negation() : SV_Target { return float4(-A.x, -(-A.y), -C.y, -(A.x + B.x)); }
technique Negation < float4 Expected = {7, 7, 0, 5}; > { pass { PS4(Negation); } }

float4 Multiplication() : SV_Target { return A * B + C * D; }
technique Multiplication < float4 Expected = {-16, 14, -11, -50}; > { pass { PS4(Multiplication); } }

float4 Precedence() : SV_Target { return float4(Seven + 2 * 3, (Seven + 2) * 3, Seven - 4 - 2, Seven / 2 * 2); }
technique Precedence < float4 Expected = {13, 27, 1, 6}; > { pass { PS4(Precedence); } }

float4 ModuloFloatSameSign() : SV_Target { float4 x = float4(7.5, -7.5, 5.0, -0.75); float4 y = float4(2, -2, 2.5, -0.5); return x % y; }
technique ModuloFloatSameSign < float4 Expected = {1.5, -1.5, 0, -0.25}; > { pass { PS4(ModuloFloatSameSign); } }

float4 Sm3IntegerDivide() : COLOR { int4 a = A; return a / B; }
technique Sm3IntegerDivide < float4 Expected = {-3, 3, 3, -3}; > { pass { PS3(Sm3IntegerDivide); } }

float4 Sm3IntegerModulo() : COLOR { int4 a = A; return a % B; }
technique Sm3IntegerModulo < float4 Expected = {-1, 1, -1, 1}; > { pass { PS3(Sm3IntegerModulo); } }
