// Classes, interfaces and member functions.  Microsoft, "Interfaces and Classes": an interface
// declares methods only, a class derived from it must implement them all, a class holds member
// variables and methods; methods read the members by name and through `this`.  Microsoft,
// "Interfaces and Classes in Effects": an interface instance is initialised to a class instance,
// or bound per pass with BindInterfaces.  fxc links every interface call statically, for the
// compiled shader of each pass (no runtime dynamic linkage); structs may have methods too.
#include "../conformance.fxh"

interface IColor { float4 GetColor(float4 base); };
class Scaled : IColor {
    float4 scale;
    float4 GetColor(float4 base) { return base * scale; }
};
class Offset : IColor {
    float4 offset;
    float4 GetColor(float4 base) { return base + this.offset; }
};
class Tinted : IColor {
    float3 tint;
    float amount;
    float2 unused;
    float4 GetColor(float4 base) { return float4(base.xyz * tint, base.w + amount); }
};
class Constant : IColor {
    float4 GetColor(float4 base) { return float4(9, 8, 7, 6); }
};

float4 V = {1, 2, 3, 4};
Scaled g_scaled = {2, 3, 4, 5};
Offset g_offset = {10, 20, 30, 40};
Tinted g_tinted = {0.5, 2, 4, 100, 7, 8};
Constant g_constant;
IColor g_color;
IColor g_default = g_offset;

struct Counter {
    float4 total;
    void Add(float4 x) { total += x; }
    void AddTwice(float4 x) { Add(x); this.Add(x); }
    float4 Get() { return total; }
};

float4 MethodCall() : SV_Target { Counter c; c.total = V; return c.Get(); }
technique MethodCall < float4 Expected = {1, 2, 3, 4}; > { pass { PS5(MethodCall); } }

float4 MethodWritesField() : SV_Target { Counter c; c.total = 1; c.Add(V); c.AddTwice(V); return c.Get(); }
technique MethodWritesField < float4 Expected = {4, 7, 10, 13}; > { pass { PS5(MethodWritesField); } }

float4 ClassInstanceMethod() : SV_Target { return g_scaled.GetColor(V); }
technique ClassInstanceMethod < float4 Expected = {2, 6, 12, 20}; > { pass { PS5(ClassInstanceMethod); } }

float4 InterfaceCall() : SV_Target { return g_color.GetColor(V); }
technique InterfaceBoundScaled < float4 Expected = {2, 6, 12, 20}; > {
    pass { SetVertexShader(CompileShader(vs_5_0, QuadVS4()));
           SetPixelShader(BindInterfaces(CompileShader(ps_5_0, InterfaceCall()), g_scaled)); } }
technique InterfaceBoundOffset < float4 Expected = {11, 22, 33, 44}; > {
    pass { SetVertexShader(CompileShader(vs_5_0, QuadVS4()));
           SetPixelShader(BindInterfaces(CompileShader(ps_5_0, InterfaceCall()), g_offset)); } }
technique InterfaceBoundPackedFields < float4 Expected = {0.5, 4, 12, 104}; > {
    pass { SetVertexShader(CompileShader(vs_5_0, QuadVS4()));
           SetPixelShader(BindInterfaces(CompileShader(ps_5_0, InterfaceCall()), g_tinted)); } }
technique InterfaceBoundFieldless < float4 Expected = {9, 8, 7, 6}; > {
    pass { SetVertexShader(CompileShader(vs_5_0, QuadVS4()));
           SetPixelShader(BindInterfaces(CompileShader(ps_5_0, InterfaceCall()), g_constant)); } }

float4 Through(float4 x) { return g_default.GetColor(x); }
float4 InterfaceInitialValue() : SV_Target { return Through(V); }
technique InterfaceInitialValue < float4 Expected = {11, 22, 33, 44}; > { pass { PS5(InterfaceInitialValue); } }

// Interface parameters of the entry point (Microsoft, "Interfaces and Classes in Effects"): a
// uniform one takes a class instance in CompileShader (a ps_4_0 shader may do that: no dynamic
// linkage is left), a non-uniform one is bound by BindInterfaces, before the interface instances.
float4 UniformParameter(uniform IColor color) : SV_Target { return color.GetColor(V); }
technique UniformInterfaceParameter < float4 Expected = {2, 6, 12, 20}; > {
    pass { SetVertexShader(CompileShader(vs_4_0, QuadVS4()));
           SetPixelShader(CompileShader(ps_4_0, UniformParameter(g_scaled))); } }
technique UniformParameterThroughInstance < float4 Expected = {11, 22, 33, 44}; > {
    pass { SetVertexShader(CompileShader(vs_5_0, QuadVS4()));
           SetPixelShader(CompileShader(ps_5_0, UniformParameter(g_default))); } }

float4 BoundParameter(IColor color) : SV_Target { return color.GetColor(V) + g_color.GetColor(V); }
technique BoundInterfaceParameter < float4 Expected = {13, 28, 45, 64}; > {
    pass { SetVertexShader(CompileShader(vs_5_0, QuadVS4()));
           SetPixelShader(BindInterfaces(CompileShader(ps_5_0, BoundParameter()), g_scaled, g_offset)); } }
