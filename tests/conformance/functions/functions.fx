// Functions: in / out / inout parameters (copy-in, copy-out), overloads chosen by argument type,
// structs passed and returned by value, default parameter values, helpers calling helpers,
// arrays as parameters.  Microsoft, "Functions (DirectX HLSL)": parameters are passed by value;
// out parameters are copied back when the function returns, inout both ways; functions may be
// overloaded on parameter types; parameters may have default values.
#include "../conformance.fxh"

float4 V = {1, 2, 3, 4};
float One = 1;

void SetOut(out float a, out float2 b) { a = 5; b = float2(6, 7); }
float4 OutParameters() : COLOR { float a; float2 b; SetOut(a, b); return float4(a, b, 1); }
technique OutParameters < float4 Expected = {5, 6, 7, 1}; > { pass { PS3(OutParameters); } }

void Accumulate(inout float4 acc, float4 x) { acc += x; x = 0; }
float4 InoutParameter() : COLOR { float4 acc = 1; float4 x = V; Accumulate(acc, x); Accumulate(acc, x); return acc + x * 0; }
technique InoutParameter < float4 Expected = {3, 5, 7, 9}; > { pass { PS3(InoutParameter); } }

void Clobber(float4 x) { x = 0; }
float4 InParameterIsACopy() : COLOR { float4 a = V; Clobber(a); return a; }
technique InParameterIsACopy < float4 Expected = {1, 2, 3, 4}; > { pass { PS3(InParameterIsACopy); } }

void SwapOut(inout float a, inout float b) { float t = a; a = b; b = t; }
float4 InoutSwap() : COLOR { float4 a = V; SwapOut(a.x, a.w); SwapOut(a.y, a.z); return a; }
technique InoutSwap < float4 Expected = {4, 3, 2, 1}; > { pass { PS3(InoutSwap); } }

void WriteLate(out float a, float b) { a = b * 2; }
float4 OutCopiedOnReturn() : COLOR { float x = 3; WriteLate(x, x); return float4(x, 0, 0, 0); }
technique OutCopiedOnReturn < float4 Expected = {6, 0, 0, 0}; > { pass { PS3(OutCopiedOnReturn); } }

float Half(float x) { return x * 0.5; }
float Half(int x) { return -1; }
float2 Half(float2 x) { return x * 0.25; }
float4 OverloadByType() : COLOR { return float4(Half(3.0), Half(3), Half(float2(4, 8) * One)); }
technique OverloadByType < float4 Expected = {1.5, -1, 1, 2}; > { pass { PS3(OverloadByType); } }

float Pick(float a, float b) { return 1; }
float Pick(float4 a, float4 b) { return 4; }
float4 OverloadByDimension() : COLOR { return float4(Pick(One, One), Pick(V, V), Pick(V.x, 2.0), 0); }
technique OverloadByDimension < float4 Expected = {1, 4, 1, 0}; > { pass { PS3(OverloadByDimension); } }

int Kind(int x) { return 1; }
int Kind(uint x) { return 2; }
int Kind(float x) { return 3; }
float4 OverloadIntUintFloat() : SV_Target { return float4(Kind(1), Kind(1u), Kind(1.0), Kind(true ? 2u : 3u)); }
technique OverloadIntUintFloat < float4 Expected = {1, 2, 3, 2}; > { pass { PS4(OverloadIntUintFloat); } }

struct Light { float3 dir; float power; };
Light MakeLight(float3 d, float p) { Light l; l.dir = d; l.power = p; return l; }
float Shade(Light l) { l.power *= 2; return dot(l.dir, float3(0, 0, 1)) * l.power; }
float4 StructByValue() : COLOR { Light l = MakeLight(float3(0, 0.5, 1) * One, 3); float s = Shade(l); return float4(s, l.power, l.dir.yz); }
technique StructByValue < float4 Expected = {6, 3, 0.5, 1}; > { pass { PS3(StructByValue); } }

struct Pair { float a; float b; };
void Fill(out Pair p) { p.a = 1; p.b = 2; }
Pair Flip(Pair p) { Pair q; q.a = p.b; q.b = p.a; return q; }
float4 StructOutAndReturn() : COLOR { Pair p; Fill(p); Pair q = Flip(p); Pair r = q; r.a = 9; return float4(p.a, q.a, q.b, r.a); }
technique StructOutAndReturn < float4 Expected = {1, 2, 1, 9}; > { pass { PS3(StructOutAndReturn); } }

struct Nested { Pair inner; float4 v; };
float4 NestedStruct() : COLOR { Nested n; n.inner.a = 3; n.inner.b = 4; n.v = V; Nested m = n; m.inner.a = 0; return float4(n.inner.a, m.inner.a, m.inner.b, m.v.w); }
technique NestedStruct < float4 Expected = {3, 0, 4, 4}; > { pass { PS3(NestedStruct); } }

float Scale(float x, float k = 10) { return x * k; }
float4 DefaultArguments() : COLOR { return float4(Scale(One), Scale(One, 2), Scale(V.y), 0); }
technique DefaultArguments < float4 Expected = {10, 2, 20, 0}; > { pass { PS3(DefaultArguments); } }

float Inner(float x) { return x + 1; }
float Middle(float x) { return Inner(x) * 2; }
float Outer(float x) { return Middle(Inner(x)) - Inner(0); }
float4 NestedCalls() : COLOR { return float4(Outer(One), Middle(One), Inner(Inner(One)), 0); }
technique NestedCalls < float4 Expected = {5, 4, 3, 0}; > { pass { PS3(NestedCalls); } }

float SumArray(float a[4]) { float s = 0; for (int i = 0; i < 4; i++) s += a[i]; return s; }
float4 ArrayParameter() : COLOR { float a[4] = { V.x, V.y, V.z, V.w }; float s = SumArray(a); a[0] = 100; return float4(s, a[0], SumArray(a), 0); }
technique ArrayParameter < float4 Expected = {10, 100, 109, 0}; > { pass { PS3(ArrayParameter); } }

float EarlyReturn(float x) { if (x > 2) return 1; return -1; }
float4 EarlyReturns() : COLOR { return float4(EarlyReturn(V.x), EarlyReturn(V.z), EarlyReturn(V.y), EarlyReturn(V.w)); }
technique EarlyReturns < float4 Expected = {-1, 1, -1, 1}; > { pass { PS3(EarlyReturns); } }

float4 Identity4(float4 x) { return x; }
float4 ReturnValueSwizzle() : COLOR { return Identity4(V).wzyx + Identity4(V.xxxx); }
technique ReturnValueSwizzle < float4 Expected = {5, 4, 3, 2}; > { pass { PS3(ReturnValueSwizzle); } }

float Counter(inout float c) { c += 1; return c; }
float4 SideEffectsInSequence() : COLOR { float c = 0; float a = Counter(c); float b = Counter(c); return float4(a, b, c, 0); }
technique SideEffectsInSequence < float4 Expected = {1, 2, 2, 0}; > { pass { PS3(SideEffectsInSequence); } }

float4 UniformParameterOfEntry(uniform float k) : COLOR { return V * k; }
technique UniformParameterOfEntry < float4 Expected = {2, 4, 6, 8}; > { pass { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 UniformParameterOfEntry(2.0); } }

float4 UniformFromParameter(uniform float4 k) : COLOR { return k.wzyx; }
technique UniformFromParameter < float4 Expected = {4, 3, 2, 1}; > { pass { VertexShader = compile vs_3_0 QuadVS(); PixelShader = compile ps_3_0 UniformFromParameter(V); } }

void IntOut(out int i, out uint u) { i = -3; u = 7; }
float4 IntegerOutParameters() : SV_Target { int i; uint u; IntOut(i, u); return float4(i, u, i * (int)u, 0); }
technique IntegerOutParameters < float4 Expected = {-3, 7, -21, 0}; > { pass { PS4(IntegerOutParameters); } }

inline float InlineHelper(float x) { return x * x; }
float4 InlineFunction() : COLOR { return float4(InlineHelper(V.z), InlineHelper(-One), 0, 0); }
technique InlineFunction < float4 Expected = {9, 1, 0, 0}; > { pass { PS3(InlineFunction); } }

float Prototype(float x);
float4 PrototypeThenDefinition() : COLOR { return float4(Prototype(V.y), 0, 0, 0); }
float Prototype(float x) { return x + 40; }
technique PrototypeThenDefinition < float4 Expected = {42, 0, 0, 0}; > { pass { PS3(PrototypeThenDefinition); } }
