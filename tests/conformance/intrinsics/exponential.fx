// Exponentials, logarithms, powers and roots: exp, exp2, log, log10, log2, pow, sqrt, rsqrt, rcp,
// ldexp, frexp.  Microsoft: pow — "< 0, any: NAN; > 0, == 0: 1; == 0, > 0: 0; == 0, < 0: inf";
// ldexp(x, exp) = x * 2^exp; frexp returns the mantissa (|m| in [0.5, 1)) and writes the exponent
// so that x = m * 2^exp, "If the x parameter is 0, this function returns 0 for both";
// rcp — 1 / x; rsqrt — 1 / sqrt(x).
#include "../conformance.fxh"

float4 E = {1, -2, 0, 10};
float4 H = {0.5, -3, 10, -0.5};
float4 L = {2, 0.5, 100, 1};
float4 T = {1000, 0.01, 2, 1};
float4 Two = {8, 0.25, 10, 1};
float4 Base = {2, 0.5, 9, 2};
float4 Power = {10, 2, 0.5, -2};
float4 Roots = {2, 0.25, 1e6, 0};
float4 RsqrtIn = {4, 0.25, 2, 100};
float Zero = 0;
float Minus2 = -2;

float4 Exp() : COLOR { return exp(E); }
technique Exp < float4 Expected = {2.71828175, 0.135335281, 1, 22026.4648}; float RelTolerance = 1e-5; > { pass { PS3(Exp); } }

float4 Exp2() : COLOR { return exp2(H); }
technique Exp2 < float4 Expected = {1.41421354, 0.125, 1024, 0.707106769}; float RelTolerance = 1e-5; > { pass { PS3(Exp2); } }

float4 ExpLimits() : COLOR { return float4(exp(-E.w * 1000), exp2(E.w * 100), exp(E.w * 8.8), exp2(-150 * E.x)); }
technique ExpLimits < string Expected = "0 inf 1.65163627e38 0"; float RelTolerance = 1e-4; float Tolerance = 1e-30; > { pass { PS3(ExpLimits); } }

float4 Log() : COLOR { return float4(log(L.xyz), log(L.w)); }
technique Log < float4 Expected = {0.693147182, -0.693147182, 4.60517025, 0}; float Tolerance = 1e-5; float RelTolerance = 1e-5; > { pass { PS3(Log); } }

float4 Log10() : COLOR { return log10(T); }
technique Log10 < float4 Expected = {3, -2, 0.30103001, 0}; float Tolerance = 1e-5; float RelTolerance = 1e-5; > { pass { PS3(Log10); } }

float4 Log2() : COLOR { return log2(Two); }
technique Log2 < float4 Expected = {3, -2, 3.32192802, 0}; float Tolerance = 1e-5; float RelTolerance = 1e-5; > { pass { PS3(Log2); } }

float4 LogOfZeroAndNegative() : SV_Target { return float4(log(Zero), log2(Zero), log10(Zero), log(Minus2)); }
technique LogOfZeroAndNegative < string Expected = "-inf -inf -inf nan"; > { pass { PS4(LogOfZeroAndNegative); } }

float4 Pow() : COLOR { return pow(Base, Power); }
technique Pow < float4 Expected = {1024, 0.25, 3, 0.25}; float RelTolerance = 1e-5; > { pass { PS3(Pow); } }

float4 PowFractional() : COLOR { return float4(pow(1.5 * L.w, 2.5 * L.w), pow(L.z, 0.5), pow(L.x, -L.x), pow(L.y, 3)); }
technique PowFractional < float4 Expected = {2.75567603, 10, 0.25, 0.125}; float RelTolerance = 1e-5; > { pass { PS3(PowFractional); } }

float4 PowZeroCases() : SV_Target { return float4(pow(Zero, 3), pow(L.x, 0), pow(Zero, 0.5), pow(L.y, 0)); }
technique PowZeroCases < float4 Expected = {0, 1, 0, 1}; > { pass { PS4(PowZeroCases); } }

float4 PowOfNegativeIsNan() : SV_Target { return float4(pow(Minus2, 2), pow(Minus2, 0.5), pow(Minus2, 3), 0); }
technique PowOfNegativeIsNan < string Expected = "nan nan nan 0"; >
{ pass { PS4(PowOfNegativeIsNan); } }

float4 PowOfZeroToNegativeIsInf() : SV_Target { return float4(pow(Zero, -1), pow(Zero, Minus2), 0, 0); }
technique PowOfZeroToNegativeIsInf < string Expected = "inf inf 0 0"; >
{ pass { PS4(PowOfZeroToNegativeIsInf); } }

float4 PowX = {-2, 0, 0, 4};
float4 PowY = {2, -1, 2, 0.5};
float4 PowSpecialCasesVector() : SV_Target { return pow(PowX, PowY); }
technique PowSpecialCasesVector < string Expected = "nan inf 0 2"; > { pass { PS4(PowSpecialCasesVector); } }

float4 PowSpecialCasesMatrix() : SV_Target { float2x2 m = pow((float2x2)PowX, (float2x2)PowY); return float4(m[0], m[1]); }
technique PowSpecialCasesMatrix < string Expected = "nan inf 0 2"; > { pass { PS4(PowSpecialCasesMatrix); } }

// a base that cannot be negative (saturate, abs, x * x) can still be 0
float4 PowOfNonNegativeToNegative() : SV_Target { return pow(saturate(PowX), PowY); }
technique PowOfNonNegativeToNegative < string Expected = "0 inf 0 1"; > { pass { PS4(PowOfNonNegativeToNegative); } }

float4 PowOfNonNegativeScalars() : SV_Target { return float4(pow(abs(Zero), -L.w), pow(saturate(Minus2), Minus2), pow(abs(Minus2), L.x), pow(Zero * Zero, Minus2)); }
technique PowOfNonNegativeScalars < string Expected = "inf inf 4 inf"; > { pass { PS4(PowOfNonNegativeScalars); } }

// a negative base to a power that cannot be negative, and one the shader reads
float4 PowOfNegativeToVariable() : SV_Target { return float4(pow(Minus2, L.x), pow(Minus2, L.y), pow(PowX.x, 2.0), pow(L.x, L.x)); }
technique PowOfNegativeToVariable < string Expected = "nan nan nan 4"; > { pass { PS4(PowOfNegativeToVariable); } }

// where the base is proved positive, or non-negative with a positive power: GLSL's pow as it is
float4 PowProvedInRange() : SV_Target { return float4(pow(saturate(L.y), 3), pow(max(Zero, 0.5), Minus2), pow(saturate(Zero), 2), pow(saturate(Zero) + 4, -L.y)); }
technique PowProvedInRange < float4 Expected = {0.125, 4, 0, 0.5}; float RelTolerance = 1e-5; > { pass { PS4(PowProvedInRange); } }

// constants, folded by the compiler with the same table
float4 PowFolded() : SV_Target { return float4(pow(-2.0, 2.0), pow(0.0, -1.0), pow(0.0, 2.0), pow(4.0, 0.5)); }
technique PowFolded < string Expected = "nan inf 0 2"; > { pass { PS4(PowFolded); } }

float4 Sqrt() : COLOR { return sqrt(Roots); }
technique Sqrt < float4 Expected = {1.41421354, 0.5, 1000, 0}; float RelTolerance = 1e-6; > { pass { PS3(Sqrt); } }

float4 SqrtOfNegativeIsNan() : SV_Target { return float4(sqrt(Minus2), sqrt(-Zero), rsqrt(Zero), rsqrt(Minus2)); }
technique SqrtOfNegativeIsNan < string Expected = "nan 0 inf nan"; > { pass { PS4(SqrtOfNegativeIsNan); } }

float4 Rsqrt() : COLOR { return rsqrt(RsqrtIn); }
technique Rsqrt < float4 Expected = {0.5, 2, 0.707106769, 0.100000001}; float RelTolerance = 1e-5; > { pass { PS3(Rsqrt); } }

float4 Rcp() : SV_Target { return rcp(float4(Base.xy, -4 * L.w, 0.125 * L.w)); }
technique Rcp < float4 Expected = {0.5, 2, -0.25, 8}; float RelTolerance = 1e-6; > { pass { PS5(Rcp); } }

float4 RcpOfZero() : SV_Target { return float4(rcp(Zero), rcp(-Zero), 1 / Zero, -1 / Zero); }
technique RcpOfZero < string Expected = "inf -inf inf -inf"; > { pass { PS5(RcpOfZero); } }

float4 Ldexp() : COLOR { return ldexp(float4(1.5, -3, 0.75, 5), float4(2, -1, 10, 0) * L.w); }
technique Ldexp < float4 Expected = {6, -1.5, 768, 5}; > { pass { PS3(Ldexp); } }

float4 FrexpMantissa() : COLOR { float4 e; return frexp(float4(8, 0.3, -5, 1) * L.w, e); }
technique FrexpMantissa <
    float4 Expected = {0.5, 0.6, -0.625, 0.5}; > { pass { PS3(FrexpMantissa); } }

float4 FrexpExponent() : COLOR { float4 e; frexp(float4(8, 0.3, -5, 1) * L.w, e); return e; }
technique FrexpExponent <
    float4 Expected = {4, -1, 3, 1}; > { pass { PS3(FrexpExponent); } }

float4 FrexpOfZero() : COLOR { float e; float m = frexp(Zero, e); return float4(m, e, 0, 1); }
technique FrexpOfZero <
    float4 Expected = {0, 0, 0, 1}; > { pass { PS3(FrexpOfZero); } }

float4 ExpLogInverse() : COLOR { return log(exp(H)) + log2(exp2(H)); }
technique ExpLogInverse < float4 Expected = {1, -6, 20, -1}; float Tolerance = 1e-5; float RelTolerance = 1e-5; > { pass { PS3(ExpLogInverse); } }
