// Conversions between float, int, uint and bool, on values the shader reads at run time
// (parameters), so that the driver, not fxc's constant folder, computes them.
// Microsoft: ftoi / ftou (sm4 asm): "Rounding is always performed towards zero ... Inputs are
// clamped to the range [-2147483648.999f ... 2147483647.999f] (ftou: [0.0f ... 4294967295.999f])
// prior to conversion, and input NaN values produce a zero result."  Casting (HLSL): bool is
// true for any non-zero value; true converts to 1.
#include "../conformance.fxh"

float4 F = {-1.7, 1.7, -0.5, 2.999};
float4 G = {3.9, 0.2, 7.5, 100.99};
float4 Big = {1e10, -1e10, 4294967296.0, -1.0};
float Zero = 0;
int4 I = {-3, 0, 5, -2147483647};
int IntMax = 2147483647;
int Int24 = 16777217;
uint UintMax = 4294967295;
float4 Z = {0, -0.0, 0.5, -2};
int4 B = {0, 1, -5, 256};

float4 FloatToIntTruncates() : SV_Target { return (int4)F; }
technique FloatToIntTruncates < float4 Expected = {-1, 1, 0, 2}; > { pass { PS4(FloatToIntTruncates); } }

float4 FloatToUintTruncates() : SV_Target { return (uint4)G; }
technique FloatToUintTruncates < float4 Expected = {3, 0, 7, 100}; > { pass { PS4(FloatToUintTruncates); } }

float4 FloatToIntImplicit() : SV_Target { int a = F.x; int b = F.y; int c = F.z; int d = -F.w; return float4(a, b, c, d); }
technique FloatToIntImplicit < float4 Expected = {-1, 1, 0, -2}; > { pass { PS4(FloatToIntImplicit); } }

float4 FloatToIntClampsHigh() : SV_Target { int a = (int)Big.x; return float4(a >> 16, a & 0xFFFF, 0, 0); }
technique FloatToIntClampsHigh < float4 Expected = {32767, 65535, 0, 0}; > { pass { PS4(FloatToIntClampsHigh); } }

float4 FloatToIntClampsLow() : SV_Target { int a = (int)Big.y; return float4(a >> 16, a & 0xFFFF, 0, 0); }
// passes where the hardware conversion saturates (x86, NVIDIA), though GLSL leaves it undefined
technique FloatToIntClampsLow < float4 Expected = {-32768, 0, 0, 0}; > { pass { PS4(FloatToIntClampsLow); } }

float4 FloatToUintClamps() : SV_Target { uint a = (uint)Big.z; uint b = (uint)Big.w; return float4(a >> 16, a & 0xFFFF, b, 0); }
technique FloatToUintClamps < float4 Expected = {65535, 65535, 0, 0}; > { pass { PS4(FloatToUintClamps); } }

float4 NanToIntIsZero() : SV_Target { float n = Zero / Zero; return float4((int)n, (uint)n, 0, 1); }
technique NanToIntIsZero < float4 Expected = {0, 0, 0, 1}; > { pass { PS4(NanToIntIsZero); } }

// The edges: 2^31 - 1 and 2^32 - 1 are not floats; the floats next to them are 2^31 - 128 (kept),
// 2^31 (clamped to 2^31 - 1), -2^31 (kept), -2^31 - 256 (clamped to -2^31); below 2^32, 2^32 - 256
float4 Edges = {2147483520.0, 2147483648.0, -2147483648.0, -2147483904.0};
float4 UintEdges = {4294967040.0, 4294967296.0, -0.5, 0.999};
float4 FloatToIntEdges() : SV_Target { int4 i = (int4)Edges; return float4(i.x & 0xFFFF, i.y & 0xFFFF, i.z >> 16, i.w >> 16); }
technique FloatToIntEdges < float4 Expected = {65408, 65535, -32768, -32768}; > { pass { PS4(FloatToIntEdges); } }

float4 FloatToIntEdgesScalar() : SV_Target { int a = (int)Edges.x; int b = (int)Edges.y; int c = (int)Edges.z; int d = (int)Edges.w; return float4(a & 0xFFFF, b & 0xFFFF, c >> 16, d >> 16); }
technique FloatToIntEdgesScalar < float4 Expected = {65408, 65535, -32768, -32768}; > { pass { PS4(FloatToIntEdgesScalar); } }

float4 FloatToUintEdges() : SV_Target { uint4 u = (uint4)UintEdges; return float4(u.x & 0xFFFF, u.y & 0xFFFF, u.z, u.w); }
technique FloatToUintEdges < float4 Expected = {65280, 65535, 0, 0}; > { pass { PS4(FloatToUintEdges); } }

float4 FloatToUintEdgesScalar() : SV_Target { uint a = (uint)UintEdges.x; uint b = (uint)UintEdges.y; uint c = (uint)UintEdges.z; uint d = (uint)UintEdges.w; return float4(a & 0xFFFF, b >> 16, c, d); }
technique FloatToUintEdgesScalar < float4 Expected = {65280, 65535, 0, 0}; > { pass { PS4(FloatToUintEdgesScalar); } }

float4 InfinityToInt() : SV_Target { int a = (int)(1 / Zero); int b = (int)(-1 / Zero); uint c = (uint)(1 / Zero); uint d = (uint)(-1 / Zero); return float4(a >> 16, b >> 16, c & 0xFFFF, d); }
technique InfinityToInt < float4 Expected = {32767, -32768, 65535, 0}; > { pass { PS4(InfinityToInt); } }

float4 NanToIntVector() : SV_Target { float4 m = float4(Zero / Zero, G.x - 1.4, -(Zero / Zero), -F.w * 2.64); return (int4)m; }
technique NanToIntVector < float4 Expected = {0, 2, 0, -7}; > { pass { PS4(NanToIntVector); } }

float4 NanToUintVector() : SV_Target { float4 m = float4(Zero / Zero, G.x - 1.4, -(Zero / Zero), -F.w * 2.64); return (uint4)m; }
technique NanToUintVector < float4 Expected = {0, 2, 0, 0}; > { pass { PS4(NanToUintVector); } }

float4 FloatArgumentsOfIntConstructor() : SV_Target { int4 c = int4(Big.xy, Zero / Zero, G.x - 1.4); return float4(c.x >> 16, c.y >> 16, c.z, c.w); }
technique FloatArgumentsOfIntConstructor < float4 Expected = {32767, -32768, 0, 2}; > { pass { PS4(FloatArgumentsOfIntConstructor); } }

// constants, folded by the compiler with the same rule
float4 FoldedFloatToIntClamps() : SV_Target { return float4((int)3e9 >> 16, (int)-3e9 >> 16, (uint)5e9 & 0xFFFF, (uint)-1.5 + (int)(0.0 / 0.0)); }
technique FoldedFloatToIntClamps < float4 Expected = {32767, -32768, 65535, 0}; > { pass { PS4(FoldedFloatToIntClamps); } }

float4 IntToFloat() : SV_Target { return (float4)I; }
technique IntToFloat < float4 Expected = {-3, 0, 5, -2147483647}; > { pass { PS4(IntToFloat); } }

float4 IntToFloatRounds() : SV_Target { return float4((float)Int24, (float)(Int24 + 2), (float)IntMax, 0); }
technique IntToFloatRounds < float4 Expected = {16777216, 16777220, 2147483648.0, 0}; float RelTolerance = 0; > { pass { PS4(IntToFloatRounds); } }

float4 UintToFloat() : SV_Target { return float4((float)UintMax, (float)(UintMax >> 1), (float)(UintMax - UintMax), 1); }
technique UintToFloat < float4 Expected = {4294967296.0, 2147483648.0, 0, 1}; float RelTolerance = 0; > { pass { PS4(UintToFloat); } }

float4 IntOverflowWraps() : SV_Target { int a = IntMax + 1; int b = -IntMax - 2; return float4(a >> 16, b & 0xFFFF, (IntMax * 2) & 0xFFFF, 0); }
technique IntOverflowWraps < float4 Expected = {-32768, 65535, 65534, 0}; > { pass { PS4(IntOverflowWraps); } }

float4 IntToUintBits() : SV_Target { uint u = (uint)I.x; int back = (int)(u + 10u); return float4(u >> 16, u & 0xFFFF, back, 0); }
technique IntToUintBits < float4 Expected = {65535, 65533, 7, 0}; > { pass { PS4(IntToUintBits); } }

float4 FloatToBool() : SV_Target { bool4 b = (bool4)Z; return (float4)b; }
technique FloatToBool < float4 Expected = {0, 0, 1, 1}; > { pass { PS4(FloatToBool); } }

float4 IntToBool() : SV_Target { return (float4)(bool4)B; }
technique IntToBool < float4 Expected = {0, 1, 1, 1}; > { pass { PS4(IntToBool); } }

float4 BoolToInt() : SV_Target { bool4 b = Z != 0; int4 i = b; return i * 3; }
technique BoolToInt < float4 Expected = {0, 0, 3, 3}; > { pass { PS4(BoolToInt); } }

float4 BoolInCondition() : SV_Target { return float4(B.x ? 1 : 2, B.z ? 3 : 4, Z.y ? 5 : 6, Z.z ? 7 : 8); }
technique BoolInCondition < float4 Expected = {2, 3, 6, 7}; > { pass { PS4(BoolInCondition); } }

float4 ScalarPromotion() : SV_Target { float4 v = F.y; int4 i = I.z; return v + i; }
technique ScalarPromotion < float4 Expected = {6.7, 6.7, 6.7, 6.7}; > { pass { PS4(ScalarPromotion); } }

float4 VectorTruncation() : SV_Target { float2 v = G; float s = G; return float4(v, s, 0); }
technique VectorTruncation < float4 Expected = {3.9, 0.2, 3.9, 0}; > { pass { PS4(VectorTruncation); } }

float4 MixedArithmeticPromotes() : SV_Target { int i = I.z; uint u = 2u; return float4(i / 2, i / 2.0, i * F.y, (i - 7) / (int)u); }
technique MixedArithmeticPromotes < float4 Expected = {2, 2.5, 8.5, -1}; > { pass { PS4(MixedArithmeticPromotes); } }

float4 Sm3FloatToIntTruncates() : COLOR { int4 i = (int4)F; return i; }
technique Sm3FloatToIntTruncates < float4 Expected = {-1, 1, 0, 2}; > { pass { PS3(Sm3FloatToIntTruncates); } }

float4 Sm3BoolConversions() : COLOR { bool4 b = (bool4)Z; return float4(b) + float4(true, false, 0, 0); }
technique Sm3BoolConversions < float4 Expected = {1, 0, 1, 1}; > { pass { PS3(Sm3BoolConversions); } }

float4 HalfIsFloatOnDesktop() : SV_Target { half h = G.z; min16float m = G.x; return float4(h, m, h * 2, 0); }
technique HalfIsFloatOnDesktop < float4 Expected = {7.5, 3.9, 15, 0}; float Tolerance = 2e-3; > { pass { PS4(HalfIsFloatOnDesktop); } }
