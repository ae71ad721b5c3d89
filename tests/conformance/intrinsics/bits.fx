// Bit casts and bit operations (ps_5_0): asuint, asint, asfloat, countbits, firstbithigh,
// firstbitlow, reversebits, f32tof16, f16tof32, and D3DCOLORtoUBYTE4.  32-bit results are
// written as their high and low 16 bits.  Microsoft: firstbithigh — "Gets the location of the
// first set bit starting from the highest order bit and working downward ... For a signed
// integer, the first significant bit is zero for a negative number"; both return -1
// (0xFFFFFFFF) when there is no such bit; f32tof16 — the float16 bits in the low 16 bits.
#include "../conformance.fxh"

float4 F = {1.0, -0.0, -2.5, 3.14159274};
float Zero = 0;
uint4 Bits = {0x3F800000, 0x40490FDB, 0x7F800000, 0xFF800000};
uint NanBits = 0x7FC00000;
uint4 Counted = {0, 0xFFFFFFFF, 0xA5, 0x80000001};
uint4 High = {0x00010000, 1, 0, 0x80000000};
int4 Signed = {-1, -2, -8, 5};
uint4 Low = {0x00010000, 0, 0x80000000, 12};
uint4 Reverse = {1, 0x0000000F, 0x12345678, 0};
float4 Halves = {1.0, -2.0, 65504.0, 0.5};
uint4 HalfBits = {0x3C00, 0xC000, 0x7BFF, 0x0001};

float4 AsuintPatterns() : SV_Target { uint4 u = asuint(F); return float4(u.x >> 16, u.y >> 16, u.z >> 16, u.w & 0xFFFF); }
technique AsuintPatterns < float4 Expected = {16256, 32768, 49184, 4059}; > { pass { PS5(AsuintPatterns); } }

float4 AsuintOfInfinity() : SV_Target { uint u = asuint(1 / Zero); uint v = asuint(-1 / Zero); return float4(u >> 16, u & 0xFFFF, v >> 16, 0); }
technique AsuintOfInfinity < float4 Expected = {32640, 0, 65408, 0}; > { pass { PS5(AsuintOfInfinity); } }

float4 AsintNegative() : SV_Target { int i = asint(-F.x); return float4(i >> 16, i & 0xFFFF, asint(F.x) >> 23, asint(F.y) < 0); }
technique AsintNegative < float4 Expected = {-16512, 0, 127, 1}; > { pass { PS5(AsintNegative); } }

float4 Asfloat() : SV_Target { return asfloat(Bits.xyyx); }
technique Asfloat < float4 Expected = {1, 3.14159274, 3.14159274, 1}; > { pass { PS5(Asfloat); } }

float4 AsfloatSpecials() : SV_Target { return float4(asfloat(Bits.z), asfloat(Bits.w), asfloat(NanBits), asfloat(asint(-F.z))); }
technique AsfloatSpecials < string Expected = "inf -inf nan 2.5"; > { pass { PS5(AsfloatSpecials); } }

float4 AsfloatInt() : SV_Target { int i = -1082130432; return float4(asfloat(i * (int)F.x), asfloat(0), asfloat(0x3F000000), 0); }
technique AsfloatInt < float4 Expected = {-1, 0, 0.5, 0}; > { pass { PS5(AsfloatInt); } }

float4 Countbits() : SV_Target { return countbits(Counted); }
technique Countbits <
    float4 Expected = {0, 32, 4, 2}; > { pass { PS5(Countbits); } }

float4 FirstbithighUnsigned() : SV_Target { return (int4)firstbithigh(High); }
technique FirstbithighUnsigned <
    float4 Expected = {16, 0, -1, 31}; > { pass { PS5(FirstbithighUnsigned); } }

float4 FirstbithighSigned() : SV_Target { return firstbithigh(Signed); }
technique FirstbithighSigned <
    float4 Expected = {-1, 0, 2, 2}; > { pass { PS5(FirstbithighSigned); } }

float4 Firstbitlow() : SV_Target { return (int4)firstbitlow(Low); }
technique Firstbitlow <
    float4 Expected = {16, -1, 31, 2}; > { pass { PS5(Firstbitlow); } }

float4 FirstbitlowSigned() : SV_Target { return firstbitlow(Signed); }
technique FirstbitlowSigned <
    float4 Expected = {0, 1, 3, 0}; > { pass { PS5(FirstbitlowSigned); } }

float4 Reversebits() : SV_Target { uint4 r = reversebits(Reverse); return float4(r.x >> 16, r.y >> 16, r.z >> 16, r.z & 0xFFFF); }
technique Reversebits <
    float4 Expected = {32768, 61440, 7786, 11336}; > { pass { PS5(Reversebits); } }

float4 F32tof16() : SV_Target { return f32tof16(Halves); }
technique F32tof16 < float4 Expected = {15360, 49152, 31743, 14336}; > { pass { PS5(F32tof16); } }

float4 F32tof16Infinity() : SV_Target { return float4(f32tof16(1 / Zero), f32tof16(-1 / Zero), f32tof16(Zero), f32tof16(-Zero)); }
technique F32tof16Infinity < float4 Expected = {31744, 64512, 0, 32768}; > { pass { PS5(F32tof16Infinity); } }

float4 F16tof32() : SV_Target { return f16tof32(HalfBits); }
technique F16tof32 < float4 Expected = {1, -2, 65504, 5.96046448e-08}; float Tolerance = 0; > { pass { PS5(F16tof32); } }

float4 F16tof32Specials() : SV_Target { return float4(f16tof32(0x7C00 + HalfBits.w - 1), f16tof32(0xFC00 + HalfBits.w - 1), f16tof32(0x8000), f16tof32(0x3555)); }
technique F16tof32Specials < string Expected = "inf -inf 0 0.333251953"; > { pass { PS5(F16tof32Specials); } }

float4 F32tof16TwoAndThree() : SV_Target { uint2 a = f32tof16(Halves.xy); uint3 b = f32tof16(Halves.yzw); return float4(a.y, b.x, b.z, a.x); }
technique F32tof16TwoAndThree < float4 Expected = {49152, 49152, 14336, 15360}; > { pass { PS5(F32tof16TwoAndThree); } }

// only the low 16 bits hold the half
float4 F16tof32IgnoresHighBits() : SV_Target { return f16tof32(HalfBits | 0xFFFF0000); }
technique F16tof32IgnoresHighBits < float4 Expected = {1, -2, 65504, 5.96046448e-08}; float Tolerance = 0; float RelTolerance = 0; > { pass { PS5(F16tof32IgnoresHighBits); } }

float4 F16tof32TwoAndThree() : SV_Target { uint4 j = HalfBits | 0xABCD0000; float2 a = f16tof32(j.xy); float3 b = f16tof32(j.yzw); return float4(a.x, a.y * b.x, b.y, b.z); }
technique F16tof32TwoAndThree < float4 Expected = {1, 4, 65504, 5.96046448e-08}; float Tolerance = 0; float RelTolerance = 0; > { pass { PS5(F16tof32TwoAndThree); } }

float4 ColorToUbyte4() : SV_Target { return D3DCOLORtoUBYTE4(float4(1, 0.6, 0.2, 0) * F.x); }
technique ColorToUbyte4 < float4 Expected = {51, 153, 255, 0}; > { pass { PS5(ColorToUbyte4); } }

float4 ColorToUbyte4Sm3() : COLOR { int4 c = D3DCOLORtoUBYTE4(float4(0, 1, 0.5, 1) * F.x); return c; }
technique ColorToUbyte4Sm3 < float4 Expected = {127, 255, 0, 255}; > { pass { PS3(ColorToUbyte4Sm3); } }

float4 F32tof16Scalars() : SV_Target { return float4(f32tof16(Halves.x), f32tof16(Halves.y), f32tof16(Halves.z), f32tof16(Halves.w)); }
technique F32tof16Scalars < float4 Expected = {15360, 49152, 31743, 14336}; > { pass { PS5(F32tof16Scalars); } }

float4 F16tof32Scalars() : SV_Target { return float4(f16tof32(HalfBits.x), f16tof32(HalfBits.y), f16tof32(HalfBits.z), f16tof32(HalfBits.w)); }
technique F16tof32Scalars < float4 Expected = {1, -2, 65504, 5.96046448e-08}; float Tolerance = 0; > { pass { PS5(F16tof32Scalars); } }
