// Rounding and remainders: ceil, floor, frac, round, trunc, fmod, modf.
// Microsoft: round — "Halfway cases are rounded to the nearest even."; frac — the fractional
// (decimal) part, x - floor(x) (always >= 0); fmod — "x = i * y + f, where i is an integer, f has
// the same sign as x, and the absolute value of f is less than the absolute value of y";
// modf — "Splits the value x into fractional and integer parts, each of which has the same sign
// as x"; trunc — the integer part, toward zero.
#include "../conformance.fxh"

float4 Mixed = {-2.5, -0.25, 0.75, 3.5};
float4 Halves = {0.5, 1.5, 2.5, -2.5};
float4 MoreHalves = {-0.5, -1.5, 3.5, 4.5};
float4 Near = {2.4999, -2.5001, 1e7 + 1, -0.0};
float4 FmodX = {-7.5, 7.5, -1.5, 0.0};
float4 FmodY = {2.0, -2.0, 2.0, 4.0};
float4 Whole = {3.0, -4.0, 0.0, 1e20};

float4 Ceil() : COLOR { return ceil(Mixed); }
technique Ceil < float4 Expected = {-2, 0, 1, 4}; > { pass { PS3(Ceil); } }

float4 Floor() : COLOR { return floor(Mixed); }
technique Floor < float4 Expected = {-3, -1, 0, 3}; > { pass { PS3(Floor); } }

float4 CeilFloorWhole() : COLOR { return ceil(Whole) + floor(Whole); }
technique CeilFloorWhole < float4 Expected = {6, -8, 0, 2e20}; > { pass { PS3(CeilFloorWhole); } }

float4 FracOfNegatives() : COLOR { return frac(Mixed); }
technique FracOfNegatives < float4 Expected = {0.5, 0.75, 0.75, 0.5}; > { pass { PS3(FracOfNegatives); } }

float4 FracWhole() : COLOR { return frac(Whole); }
technique FracWhole < float4 Expected = {0, 0, 0, 0}; > { pass { PS3(FracWhole); } }

float4 RoundHalvesToEven() : COLOR { return round(Halves); }
technique RoundHalvesToEven < float4 Expected = {0, 2, 2, -2}; > { pass { PS3(RoundHalvesToEven); } }

float4 RoundNegativeHalvesToEven() : COLOR { return round(MoreHalves); }
technique RoundNegativeHalvesToEven < float4 Expected = {0, -2, 4, 4}; > { pass { PS3(RoundNegativeHalvesToEven); } }

float4 RoundNearHalves() : COLOR { return round(Near); }
technique RoundNearHalves < float4 Expected = {2, -3, 10000001, 0}; > { pass { PS3(RoundNearHalves); } }

float4 RoundMixed() : COLOR { return round(float4(Mixed.y, Mixed.z, -0.75, 0.25)); }
technique RoundMixed < float4 Expected = {0, 1, -1, 0}; > { pass { PS3(RoundMixed); } }

float4 Trunc() : SV_Target { return trunc(Mixed); }
technique Trunc < float4 Expected = {-2, 0, 0, 3}; > { pass { PS4(Trunc); } }

float4 TruncSm3() : COLOR { return trunc(float4(-1.9, 1.9, -0.1, 7.0)); }
technique TruncSm3 < float4 Expected = {-1, 1, 0, 7}; > { pass { PS3(TruncSm3); } }

float4 FmodSignOfX() : COLOR { return fmod(FmodX, FmodY); }
technique FmodSignOfX < float4 Expected = {-1.5, 1.5, -1.5, 0}; > { pass { PS3(FmodSignOfX); } }

float4 FmodScalar() : COLOR { return float4(fmod(FmodX.x, 3.0), fmod(-FmodX.x, -3.0), fmod(5.5, FmodY.y), fmod(FmodX.z, 0.5)); }
technique FmodScalar < float4 Expected = {-1.5, 1.5, 1.5, 0}; > { pass { PS3(FmodScalar); } }

float4 FmodSmallerThanDivisor() : COLOR { return fmod(float4(1.25, -1.25, 0.5, -0.5), FmodY.w); }
technique FmodSmallerThanDivisor < float4 Expected = {1.25, -1.25, 0.5, -0.5}; > { pass { PS3(FmodSmallerThanDivisor); } }

float4 ModfNegative() : COLOR { float4 ip; float4 f = modf(Mixed, ip); return f; }
technique ModfNegative < float4 Expected = {-0.5, -0.25, 0.75, 0.5}; > { pass { PS3(ModfNegative); } }

float4 ModfIntegerPart() : COLOR { float4 ip; modf(Mixed, ip); return ip; }
technique ModfIntegerPart < float4 Expected = {-2, 0, 0, 3}; > { pass { PS3(ModfIntegerPart); } }

float4 ModfScalar() : COLOR { float ip; float f = modf(-7.75 * FmodY.x / 2, ip); return float4(f, ip, f + ip, 0); }
technique ModfScalar < float4 Expected = {-0.75, -7, -7.75, 0}; > { pass { PS3(ModfScalar); } }

float4 ModfMatrix() : COLOR { float2x2 ip; float2x2 f = modf(float2x2(Mixed), ip); return float4(f[0], ip[1]); }
technique ModfMatrix < float4 Expected = {-0.5, -0.25, 0, 3}; > { pass { PS3(ModfMatrix); } }

float4 RoundingOnMatrices() : COLOR { float2x2 m = float2x2(Mixed); float2x2 r = floor(m) + frac(m); return float4(r[0], r[1]); }
technique RoundingOnMatrices < float4 Expected = {-2.5, -0.25, 0.75, 3.5}; > { pass { PS3(RoundingOnMatrices); } }
