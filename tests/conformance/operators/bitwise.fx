// Shifts and bitwise operators (ps_4_0).
// Microsoft, ishl / ishr / ushr (sm4 asm): the shift count is "provided by the LSB 5 bits (0-31
// range)"; ishr replicates bit 31 (arithmetic shift) for int, ushr inserts 0 for uint.
#include "../conformance.fxh"

int Minus8 = -8;
int One = 1;
uint High = 0xF0000000;
int Shift33 = 33;
int Shift32 = 32;
int4 X = {12, 10, -1, 0x0F0F};
int4 Y = {10, 6, 0x00FF, 0x00FF};
uint Pattern = 0xA5A5A5A5;

float4 ArithmeticShiftRight() : SV_Target { return float4(Minus8 >> 1, Minus8 >> 3, -1 >> 31, 7 >> 1); }
technique ArithmeticShiftRight < float4 Expected = {-4, -1, -1, 3}; > { pass { PS4(ArithmeticShiftRight); } }

float4 LogicalShiftRight() : SV_Target { return float4(High >> 28, High >> 31, (High >> 4) >> 24, 0); }
technique LogicalShiftRight < float4 Expected = {15, 1, 15, 0}; > { pass { PS4(LogicalShiftRight); } }

float4 ShiftLeft() : SV_Target { int m = One << 31; return float4(One << 4, (One << 30) >> 28, m >> 16, (High << 1) >> 28); }
technique ShiftLeft < float4 Expected = {16, 4, -32768, 14}; > { pass { PS4(ShiftLeft); } }

float4 ShiftCountMasked() : SV_Target { return float4(One << Shift33, 8 >> Shift33, One << Shift32, (uint)High >> Shift32 >> 28); }
technique ShiftCountMasked < float4 Expected = {2, 4, 1, 15}; > { pass { PS4(ShiftCountMasked); } }

// Mesa masks shift counts itself (NIR's shifts read the low 5 bits), so these pass there with or
// without fxc's mask; a driver whose shifts do not mask (a count >= 32 giving 0) fails them unmasked
int4 Counts = {32, 33, 63, -1};
float4 ShiftCountMaskedVector() : SV_Target { int4 r = (int4)1 << Counts; return float4(r.x, r.y, r.z >> 16, r.w >> 16); }
technique ShiftCountMaskedVector < float4 Expected = {1, 2, -32768, -32768}; > { pass { PS4(ShiftCountMaskedVector); } }

float4 ShiftRightCountMaskedVector() : SV_Target { uint4 u = (uint4)0x80000000 >> Counts; return float4(u.x >> 16, u.y >> 16, u.z, u.w); }
technique ShiftRightCountMaskedVector < float4 Expected = {32768, 16384, 1, 1}; > { pass { PS4(ShiftRightCountMaskedVector); } }

float4 ShiftAssignCountMasked() : SV_Target { int a = One; a <<= Shift33; int b = 64; b >>= Shift33; uint c = High; c >>= Shift32; return float4(a, b, c >> 28, 0); }
technique ShiftAssignCountMasked < float4 Expected = {2, 32, 15, 0}; > { pass { PS4(ShiftAssignCountMasked); } }

float4 ShiftConstantCountMasked() : SV_Target { return float4(One << 33, (One << 4) >> 34, One << -31, 0); }
technique ShiftConstantCountMasked < float4 Expected = {2, 4, 2, 0}; > { pass { PS4(ShiftConstantCountMasked); } }

float4 BitwiseAnd() : SV_Target { return X & Y; }
technique BitwiseAnd < float4 Expected = {8, 2, 255, 15}; > { pass { PS4(BitwiseAnd); } }

float4 BitwiseOr() : SV_Target { return X | Y; }
technique BitwiseOr < float4 Expected = {14, 14, -1, 4095}; > { pass { PS4(BitwiseOr); } }

float4 BitwiseXor() : SV_Target { return X ^ Y; }
technique BitwiseXor < float4 Expected = {6, 12, -256, 4080}; > { pass { PS4(BitwiseXor); } }

float4 BitwiseNot() : SV_Target { return float4(~X.x, ~X.z, (~Pattern) >> 24, ~0u >> 28); }
technique BitwiseNot < float4 Expected = {-13, 0, 90, 15}; > { pass { PS4(BitwiseNot); } }

float4 UnsignedPatterns() : SV_Target { uint p = Pattern; return float4(p >> 24, (p >> 8) & 0xFF, p & 0xF, (p ^ 0xFFFFFFFF) & 0xFF); }
technique UnsignedPatterns < float4 Expected = {165, 165, 5, 90}; > { pass { PS4(UnsignedPatterns); } }

float4 ShiftVectors() : SV_Target { int4 s = int4(0, 1, 2, 3); return (int4)16 >> s; }
technique ShiftVectors < float4 Expected = {16, 8, 4, 2}; > { pass { PS4(ShiftVectors); } }

float4 ShiftPrecedence() : SV_Target { return float4(One << 2 + 1, (One << 2) + 1, 6 & 3 | 8, 1 | 2 ^ 3); }
technique ShiftPrecedence < float4 Expected = {8, 5, 10, 1}; > { pass { PS4(ShiftPrecedence); } }
