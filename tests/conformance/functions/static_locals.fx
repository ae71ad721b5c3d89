// Static local variables.  Microsoft, "Variable Syntax": `static` on a local "Mark[s] a local
// variable so that it is initialized one time and persists between function calls. If the
// declaration does not include an initializer, the value is set to zero."  fxc makes each one a
// private global of the shader, set at the start of main (once per shader invocation, as a static
// global is); each stage has its own.
#include "../conformance.fxh"

float One = 1;
float Three = 3;

// The value persists: the second call sees the first call's increment.
float Counter() { static int n; n++; return n; }
float4 CounterPersists() : SV_Target { float a = Counter(); float b = Counter(); return float4(a, b, 0, 1); }
technique CounterPersists < float4 Expected = {1, 2, 0, 1}; > { pass { PS4(CounterPersists); } }

// Two functions' statics of one name are two variables; a global of that name is a third.
static float n = 100;
float Tens() { static float n = 10; n += 10; return n; }
float Ones() { static float n; n += 1; return n; }
float4 SameNameInTwoFunctions() : COLOR
{
    float a = Tens(); float b = Ones(); float c = Tens(); float d = Ones();
    return float4(a, b, c + d, n);
}
technique SameNameInTwoFunctions < float4 Expected = {20, 1, 32, 100}; > { pass { PS3(SameNameInTwoFunctions); } }

// Without an initialiser every component is zero: scalars, vectors, matrices, bools, structs.
struct Parts { float a; int2 b; bool c; };
float4 ZeroInitialised() : SV_Target
{
    static float4 v; static int i; static uint u; static bool b; static float2x2 m; static Parts p;
    return float4(v.x + v.w + m._m11, i + u, b || p.c, p.a + p.b.y);
}
technique ZeroInitialised < float4 Expected = {0, 0, 0, 0}; > { pass { PS4(ZeroInitialised); } }

// An initialiser may read effect parameters; it runs once, not at each call.
float FromParameter() { static float s = One * 3; s += One; return s; }
float4 InitialiserFromParameter() : COLOR { float a = FromParameter(); float b = FromParameter(); return float4(a, b, FromParameter(), 0); }
technique InitialiserFromParameter < float4 Expected = {4, 5, 6, 0}; > { pass { PS3(InitialiserFromParameter); } }

// ... and the function's constants, whose values are known before any call.
float FromConstant() { const float k = 2; static float s = k * 3; s += One; return s; }
float4 InitialiserFromLocalConstant() : COLOR { float a = FromConstant(); return float4(a, FromConstant(), 0, 1); }
technique InitialiserFromLocalConstant < float4 Expected = {7, 8, 0, 1}; > { pass { PS3(InitialiserFromLocalConstant); } }

// An initialiser may call a function with statics of its own: theirs, constant, are set first.
float Later();
float CallsLater() { static float a = Later() * 10; a += 1; return a; }
float Later() { static float c = 5; c += 1; return c; }
float4 InitialiserCallsAFunction() : COLOR { float x = CallsLater(); return float4(x, Later(), CallsLater(), 0); }
technique InitialiserCallsAFunction < float4 Expected = {61, 7, 62, 0}; > { pass { PS3(InitialiserCallsAFunction); } }

// A static in a loop's body is initialised once, not at each iteration.
float4 InitialisedOnceInALoop() : SV_Target
{
    int total = 0;
    for (int i = 0; i < 3; i++) { static int k = 5; k++; total += k; }
    return float4(total, 0, 0, 1);
}
technique InitialisedOnceInALoop < float4 Expected = {21, 0, 0, 1}; > { pass { PS4(InitialisedOnceInALoop); } }

// Arrays and structs persist element by element.
struct Acc { float sum; int count; };
float Push(float x)
{
    static float history[4];
    static int next;
    static Acc acc;
    history[next] = x;
    next++;
    acc.sum += x;
    acc.count++;
    return history[0] + history[1] * 10 + history[2] * 100 + history[3] * 1000;
}
float4 StaticArrayAndStruct() : SV_Target
{
    Push(One); Push(2 * One); float h = Push(Three);
    return float4(h, 0, 0, 0);
}
technique StaticArrayAndStruct < float4 Expected = {321, 0, 0, 0}; > { pass { PS4(StaticArrayAndStruct); } }

float AccState() { static float2 a = {1, 2}; a = a.yx + One; return a.x * 10 + a.y; }
float4 StaticVectorWithList() : COLOR { float x = AccState(); float y = AccState(); return float4(x, y, 0, 1); }
technique StaticVectorWithList < float4 Expected = {32, 34, 0, 1}; > { pass { PS3(StaticVectorWithList); } }

// A function called from both stages: the vertex shader's calls and the pixel shader's count apart.
float Tick() { static float t; t += 1; return t; }
struct TickOut { float4 pos : SV_Position; float vs : TEXCOORD1; };
TickOut TickVS(float4 pos : POSITION)
{
    TickOut o;
    o.pos = pos;
    Tick();
    o.vs = Tick();
    return o;
}
float4 TickPS(TickOut i) : SV_Target { float a = Tick(); return float4(i.vs, a, Tick(), 1); }
technique EachStageItsOwn < float4 Expected = {2, 1, 2, 1}; >
{ pass { SetVertexShader(CompileShader(vs_4_0, TickVS())); SetPixelShader(CompileShader(ps_4_0, TickPS())); } }

// `static const` stays a constant.
float4 StaticConstLocal() : COLOR { static const int k = 4; float a[k]; a[3] = k; return float4(a[3], k * 2, 0, 0); }
technique StaticConstLocal < float4 Expected = {4, 8, 0, 0}; > { pass { PS3(StaticConstLocal); } }
