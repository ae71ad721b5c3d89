// Literals: integer bases and suffixes, floating-point forms and suffixes, bool.
// Microsoft: "Grammar" (HLSL) — integer-literal: decimal, 0-prefixed octal, 0x hexadecimal,
// u/U and l/L suffixes; floating-literal: fractional-constant exponent-part? with f/F, h/H
// (half) or l/L (double) suffixes.
#include "../conformance.fxh"

float4 Decimal() : SV_Target { return float4(0, 7, 255, 65536); }
technique Decimal < float4 Expected = {0, 7, 255, 65536}; > { pass { PS4(Decimal); } }

float4 Hex() : SV_Target { return float4(0x10, 0xff, 0X7FFF, 0xA); }
technique Hex < float4 Expected = {16, 255, 32767, 10}; > { pass { PS4(Hex); } }

float4 Octal() : SV_Target { return float4(010, 017, 0777, 00); }
technique Octal < float4 Expected = {8, 15, 511, 0}; > { pass { PS4(Octal); } }

float4 UintSuffix() : SV_Target { uint a = 4294967295u; return float4(a >> 16, a & 0xFFFF, 10u, 0x10U); }
technique UintSuffix < float4 Expected = {65535, 65535, 10, 16}; > { pass { PS4(UintSuffix); } }

float4 LongSuffix() : SV_Target { int a = 12l; int b = 0x20L; return float4(a, b, 7u + 1L, 0); }
technique LongSuffix < float4 Expected = {12, 32, 8, 0}; > { pass { PS4(LongSuffix); } }

float4 FloatSuffix() : SV_Target { return float4(1.5f, 2.5F, 0.25f + 0.25F, 3.f); }
technique FloatSuffix < float4 Expected = {1.5, 2.5, 0.5, 3}; > { pass { PS4(FloatSuffix); } }

float4 HalfSuffix() : SV_Target { half a = 0.5h; return float4(a, 1.25H, 2.0h * 2, 0); }
technique HalfSuffix < float4 Expected = {0.5, 1.25, 4, 0}; > { pass { PS4(HalfSuffix); } }

float4 Exponents() : SV_Target { return float4(1e3, 2.5e-1, 1E+2, .5e1); }
technique Exponents < float4 Expected = {1000, 0.25, 100, 5}; > { pass { PS4(Exponents); } }

float4 FloatForms() : SV_Target { return float4(.5, 5., 0.125, 3.0e0); }
technique FloatForms < float4 Expected = {0.5, 5, 0.125, 3}; > { pass { PS4(FloatForms); } }

float4 SmallExponent() : SV_Target { return float4(1e-3 * 1000, 6.25e-2, 1.0e-10 * 1e10, 7e-1f); }
technique SmallExponent < float4 Expected = {1, 0.0625, 1, 0.7}; > { pass { PS4(SmallExponent); } }

float4 Bools() : SV_Target { return float4(true, false, (float)true + 1, !true); }
technique Bools < float4 Expected = {1, 0, 2, 0}; > { pass { PS4(Bools); } }

float4 BoolArithmetic() : SV_Target { int a = true + true; int b = (int)true * 5; return float4(a, b, false + 3, true * 2.5); }
technique BoolArithmetic < float4 Expected = {2, 5, 3, 2.5}; > { pass { PS4(BoolArithmetic); } }

float4 IntDivisionOfLiterals() : SV_Target { return float4(1 / 2, 1.0 / 2, 1 / 2.0, 3 / 2 * 2.0); }
technique IntDivisionOfLiterals < float4 Expected = {0, 0.5, 0.5, 2}; > { pass { PS4(IntDivisionOfLiterals); } }

float4 NegativeLiterals() : SV_Target { return float4(-5, -0x10, -010, -1.5e1); }
technique NegativeLiterals < float4 Expected = {-5, -16, -8, -15}; > { pass { PS4(NegativeLiterals); } }

float4 FloatRounding() : SV_Target { return float4(0.1 + 0.2, 16777217.0, 0.3, 1.0 / 3.0); }
technique FloatRounding < float4 Expected = {0.3, 16777216, 0.3, 0.333333343}; float RelTolerance = 1e-7; > { pass { PS4(FloatRounding); } }

static const int FoldedInt = -7 / 2 + 17 % 5;
static const float FoldedFloat = 1.5 * 4 - 0.5;
float4 StaticConstants() : SV_Target { return float4(FoldedInt, FoldedFloat, FoldedInt * FoldedFloat, 0); }
technique StaticConstants < float4 Expected = {-1, 5.5, -5.5, 0}; > { pass { PS4(StaticConstants); } }

float4 LiteralsInSm3() : COLOR { return float4(0x10, 010, 1.5f, 2e1); }
technique LiteralsInSm3 < float4 Expected = {16, 8, 1.5, 20}; > { pass { PS3(LiteralsInSm3); } }

float4 UintArithmeticWrap() : SV_Target { uint a = 0u - 1u; uint b = 3u - 5u; return float4(a >> 16, a & 0xFFFF, b & 0xFFFF, b >> 31); }
technique UintArithmeticWrap < float4 Expected = {65535, 65535, 65534, 1}; > { pass { PS4(UintArithmeticWrap); } }
