// Trigonometry (radians): sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, sincos,
// degrees, radians.  Microsoft: atan2(y, x) — "the arctangent of y/x ... in the range
// [-pi, pi]", the signs of both arguments select the quadrant; sincos(x, out s, out c) returns
// the sine and cosine of x; degrees(x) = x * 180 / pi, radians(x) = x * pi / 180.
#include "../conformance.fxh"

float4 A = {0.5, -2, 1.25, 0};
float Pi = 3.14159265;
float Hundred = 100;
float4 Unit = {0.5, -1, 1, 0};
float4 Hyper = {1, -2, 100, -100};

float4 Sin() : COLOR { return sin(A); }
technique Sin < float4 Expected = {0.47942555, -0.909297407, 0.948984623, 0}; float Tolerance = 1e-5; > { pass { PS3(Sin); } }

float4 Cos() : COLOR { return cos(A); }
technique Cos < float4 Expected = {0.87758255, -0.416146845, 0.315322369, 1}; float Tolerance = 1e-5; > { pass { PS3(Cos); } }

float4 Tan() : COLOR { return tan(float4(A.x, -A.y / 2, Pi / 4, 0)); }
technique Tan < float4 Expected = {0.546302497, 1.55740774, 1, 0}; float Tolerance = 1e-5; float RelTolerance = 1e-5; > { pass { PS3(Tan); } }

float4 SinCosOfPi() : COLOR { return float4(sin(Pi), cos(Pi), sin(Pi / 6), cos(Pi / 3)); }
technique SinCosOfPi < float4 Expected = {0, -1, 0.5, 0.5}; float Tolerance = 1e-5; > { pass { PS3(SinCosOfPi); } }

float4 SinCosLargeArgument() : COLOR { return float4(sin(Hundred), cos(Hundred), sin(-Hundred), 0); }
technique SinCosLargeArgument < float4 Expected = {-0.506365657, 0.862318873, 0.506365657, 0}; float Tolerance = 1e-4; > { pass { PS3(SinCosLargeArgument); } }

float4 Asin() : COLOR { return asin(Unit); }
technique Asin < float4 Expected = {0.52359879, -1.57079637, 1.57079637, 0}; float Tolerance = 5e-4; string Note = "GLSL leaves asin and acos imprecise: llvmpipe is 2e-4 off at 0.5"; > { pass { PS3(Asin); } }

float4 Acos() : COLOR { return acos(Unit); }
technique Acos < float4 Expected = {1.04719758, 3.14159274, 0, 1.57079637}; float Tolerance = 5e-4; string Note = "GLSL leaves asin and acos imprecise: llvmpipe is 2e-4 off at 0.5"; > { pass { PS3(Acos); } }

float4 Atan() : COLOR { return atan(float4(1, -10, 1e6, 0) * Unit.z); }
technique Atan < float4 Expected = {0.785398185, -1.47112763, 1.5707953, 0}; float Tolerance = 1e-5; > { pass { PS3(Atan); } }

float4 Atan2Quadrants() : COLOR { float4 y = float4(1, 1, -1, -1) * Unit.z; float4 x = float4(1, -1, -1, 1) * Unit.z; return atan2(y, x); }
technique Atan2Quadrants < float4 Expected = {0.785398185, 2.3561945, -2.3561945, -0.785398185}; float Tolerance = 1e-5; > { pass { PS3(Atan2Quadrants); } }

float4 Atan2Axes() : COLOR { float4 y = float4(0, 1, -1, 0) * Unit.z; float4 x = float4(-1, 0, 0, 1) * Unit.z; return atan2(y, x); }
technique Atan2Axes < float4 Expected = {3.14159274, 1.57079637, -1.57079637, 0}; float Tolerance = 1e-5; > { pass { PS3(Atan2Axes); } }

float4 Atan2ArgumentOrder() : COLOR { return float4(atan2(Unit.z, 2 * Unit.z), atan2(2 * Unit.z, Unit.z), 0, 0); }
technique Atan2ArgumentOrder < float4 Expected = {0.463647604, 1.10714877, 0, 0}; float Tolerance = 1e-5; > { pass { PS3(Atan2ArgumentOrder); } }

float4 Sinh() : COLOR { return float4(sinh(Hyper.xy), sinh(-Unit.w), sinh(0.5 * Unit.z)); }
technique Sinh < float4 Expected = {1.17520118, -3.62686038, 0, 0.521095276}; float Tolerance = 1e-5; float RelTolerance = 1e-5; > { pass { PS3(Sinh); } }

float4 Cosh() : COLOR { return float4(cosh(Hyper.xy), cosh(Unit.w), cosh(0.5 * Unit.z)); }
technique Cosh < float4 Expected = {1.54308069, 3.76219559, 1, 1.12762594}; float Tolerance = 1e-5; float RelTolerance = 1e-5; > { pass { PS3(Cosh); } }

float4 Tanh() : COLOR { return float4(tanh(Hyper.x), tanh(-0.5 * Unit.z), tanh(Unit.w), tanh(3 * Unit.z)); }
technique Tanh < float4 Expected = {0.761594176, -0.462117165, 0, 0.995054781}; float Tolerance = 1e-5; > { pass { PS3(Tanh); } }

float4 TanhSaturates() : COLOR { return float4(tanh(Hyper.z), tanh(Hyper.w), tanh(Hyper.z * 10), 0); }
technique TanhSaturates < float4 Expected = {1, -1, 1, 0}; float Tolerance = 1e-6; > { pass { PS3(TanhSaturates); } }

float4 Sincos() : COLOR { float2 s, c; sincos(float2(A.x, A.z), s, c); return float4(s, c); }
technique Sincos < float4 Expected = {0.47942555, 0.948984623, 0.87758255, 0.315322369}; float Tolerance = 1e-5; > { pass { PS3(Sincos); } }

float4 SincosScalar() : COLOR { float s, c; sincos(-A.y, s, c); return float4(s, c, s * s + c * c, 0); }
technique SincosScalar < float4 Expected = {0.909297407, -0.416146845, 1, 0}; float Tolerance = 1e-5; > { pass { PS3(SincosScalar); } }

float4 Degrees() : COLOR { return float4(degrees(Pi), degrees(Unit.z), degrees(-Pi / 2), degrees(Unit.w)); }
technique Degrees < float4 Expected = {180, 57.2957802, -90, 0}; float RelTolerance = 1e-5; > { pass { PS3(Degrees); } }

float4 Radians() : COLOR { return radians(float4(180, -90, 57.2957795, 0) * Unit.z); }
technique Radians < float4 Expected = {3.14159274, -1.57079637, 1, 0}; float RelTolerance = 1e-5; > { pass { PS3(Radians); } }

float4 AsinAcosOutOfRange() : SV_Target { return float4(asin(2 * Unit.z), acos(-2 * Unit.z), 0, 0); }
technique AsinAcosOutOfRange < string Expected = "nan nan 0 0"; > { pass { PS4(AsinAcosOutOfRange); } }
