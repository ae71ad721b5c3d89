// Screen-space derivatives on a 4x4 target: ddx, ddy, fwidth and the coarse / fine variants.
// TEXCOORD0 = (u, v) grows right and DOWN across the target (Direct3D's texture origin), so
// ddx(u) = ddy(v) = 1/4 (Microsoft, ddy: "the partial derivative of x with respect to the
// screen-space y-coordinate", y growing downwards); fwidth(x) = abs(ddx(x)) + abs(ddy(x)).
#include "../conformance.fxh"

float4 DdxDdy(float2 uv : TEXCOORD0) : COLOR { return float4(ddx(uv), ddy(uv)); }
technique DdxDdy < float4 Expected = {0.25, 0, 0, 0.25}; int2 Size = {4, 4}; > { pass { PS3(DdxDdy); } }

float4 Fwidth(float2 uv : TEXCOORD0) : COLOR { return float4(fwidth(uv), fwidth(uv.x * 2 - uv.y), 0); }
technique Fwidth < float4 Expected = {0.25, 0.25, 0.75, 0}; int2 Size = {4, 4}; > { pass { PS3(Fwidth); } }

float4 DdySign(float2 uv : TEXCOORD0) : COLOR { return float4(ddy(1 - uv.y), ddx(-uv.x), ddy(uv.x + uv.y), 0); }
technique DdySign < float4 Expected = {-0.25, -0.25, 0.25, 0}; int2 Size = {4, 4}; > { pass { PS3(DdySign); } }

float4 DerivativeOfQuadratic(float2 uv : TEXCOORD0) : COLOR { return float4(ddx(uv.x * uv.x), ddy(uv.y * uv.y), 0, 0); }
technique DerivativeOfQuadraticLeftQuad < float4 Expected = {0.125, 0.125, 0, 0}; int2 Size = {4, 4}; int2 Pixel = {0, 0}; > { pass { PS3(DerivativeOfQuadratic); } }
technique DerivativeOfQuadraticRightQuad < float4 Expected = {0.375, 0.375, 0, 0}; int2 Size = {4, 4}; int2 Pixel = {3, 3}; > { pass { PS3(DerivativeOfQuadratic); } }

float4 CoarseFine(float4 pos : SV_Position, float2 uv : TEXCOORD0) : SV_Target { return float4(ddx_coarse(uv.x), ddy_coarse(uv.y), ddx_fine(uv.x), ddy_fine(uv.y)); }
technique CoarseFine < float4 Expected = {0.25, 0.25, 0.25, 0.25}; int2 Size = {4, 4}; > { pass { PS5(CoarseFine); } }

float4 FineOfQuadratic(float4 pos : SV_Position, float2 uv : TEXCOORD0) : SV_Target { return float4(ddx_fine(uv.x * uv.x), ddy_fine(uv.y * uv.y), 0, 0); }
technique FineOfQuadratic < float4 Expected = {0.375, 0.375, 0, 0}; int2 Size = {4, 4}; int2 Pixel = {2, 2}; > { pass { PS5(FineOfQuadratic); } }

float4 DerivativeOfVpos(float2 vpos : VPOS) : COLOR { return float4(ddx(vpos), ddy(vpos)); }
technique DerivativeOfVpos < float4 Expected = {1, 0, 0, 1}; int2 Size = {4, 4}; > { pass { PS3(DerivativeOfVpos); } }
