// Which side of the quad faces the viewer.  Direct3D's front faces are clockwise on screen (the
// default CullMode = CCW culls counter-clockwise ones); the harness draws the quad clockwise, or
// counter-clockwise when the case says Winding = "ccw".  Microsoft: VFACE (ps_3_0) — "a negative
// value faces backwards, while a positive value faces the camera"; SV_IsFrontFace (ps_4_0) — true
// for a front face.  Culling is off.
#include "../conformance.fxh"

float4 VfacePS(float face : VFACE) : COLOR { return float4(face > 0, face < 0, 0, 1); }
technique VfaceFront < float4 Expected = {1, 0, 0, 1}; > { pass { PS3(VfacePS); } }
technique VfaceBack < float4 Expected = {0, 1, 0, 1}; string Winding = "ccw"; > { pass { PS3(VfacePS); } }

float4 VfaceSignPS(float face : VFACE) : COLOR { return float4(sign(face), 0, 0, 1); }
technique VfaceSignFront < float4 Expected = {1, 0, 0, 1}; > { pass { PS3(VfaceSignPS); } }
technique VfaceSignBack < float4 Expected = {-1, 0, 0, 1}; string Winding = "ccw"; > { pass { PS3(VfaceSignPS); } }

float4 IsFrontFacePS(bool front : SV_IsFrontFace) : SV_Target { return front ? float4(1, 0, 0, 1) : float4(0, 1, 0, 1); }
technique IsFrontFaceFront < float4 Expected = {1, 0, 0, 1}; > { pass { PS4(IsFrontFacePS); } }
technique IsFrontFaceBack < float4 Expected = {0, 1, 0, 1}; string Winding = "ccw"; > { pass { PS4(IsFrontFacePS); } }

struct FaceIn { float2 uv : TEXCOORD0; float face : VFACE; };
float4 VfaceInStructPS(FaceIn i) : COLOR { return float4(i.uv, i.face > 0 ? 2 : 3, 1); }
technique VfaceInStructBack < float4 Expected = {0.5, 0.5, 3, 1}; string Winding = "ccw"; > { pass { PS3(VfaceInStructPS); } }

float4 VfaceWithVposPS(float2 vpos : VPOS, float face : VFACE) : COLOR { return float4(vpos, face < 0, 1); }
technique VfaceWithVposBack < float4 Expected = {1, 0, 1, 1}; int2 Size = {2, 2}; int2 Pixel = {1, 0}; string Winding = "ccw"; > { pass { PS3(VfaceWithVposPS); } }
