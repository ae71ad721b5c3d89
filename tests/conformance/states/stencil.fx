// Direct3D 9 stencil states.  Microsoft, "D3DRENDERSTATETYPE" and "Stencil Buffer Techniques
// (Direct3D 9)": the test is (StencilRef & StencilMask) StencilFunc (stored & StencilMask)
// (D3DCMPFUNC: "accept the new pixel if its value is ..." the stored one, the reference being the
// new value); StencilFail runs when the stencil test fails, StencilZFail when it passes and the
// depth test fails, StencilPass when both pass; what is written is masked by StencilWriteMask.
// "D3DSTENCILOP": KEEP, ZERO, REPLACE (StencilRef), INCRSAT / DECRSAT (clamped to 0 and 2^n - 1,
// 255 for D24S8), INVERT, INCR / DECR (wrapping).  TwoSidedStencilMode = TRUE: clockwise
// triangles use Stencil*, counter-clockwise ones CCW_Stencil*; FALSE: both use Stencil*.
// Defaults: StencilEnable FALSE, ops KEEP, StencilFunc ALWAYS, masks 0xFFFFFFFF.
//
// Op cases clear the stencil buffer to a value, run pass Op (the states under test) and read
// the stencil buffer back into red (states.fxh, READ_STENCIL).  Func cases clear it to 5; passes
// Lower, Same and Higher (StencilRef 4, 5, 6) add red, green and blue where the test passes.
#include "states.fxh"

int S0 = 0;
int S1 = 1;
int S5 = 5;
int S53 = 0x35;
int S90 = 0x5A;
int S254 = 254;

#define CLEAR_STENCIL(s) "ClearSetColor=Black; ClearSetDepth=DepthOne; ClearSetStencil=" #s "; Clear=Color; Clear=Depth; Clear=Stencil;"
#define OP_SCRIPT(s) CLEAR_STENCIL(s) "Pass=Op;" READ_PASSES
#define TWICE_SCRIPT(s) CLEAR_STENCIL(s) "Pass=Op; Pass=Op2;" READ_PASSES
#define QUAD DRAW(0.5, float4(0, 0, 0, 0)); ZEnable = false; CullMode = None
#define ON StencilEnable = true

#define FUNC_SCRIPT CLEAR_STENCIL(S5) "Pass=Lower; Pass=Same; Pass=Higher;"
#define ADD ZEnable = false; AlphaBlendEnable = true; SrcBlend = One; DestBlend = One; StencilEnable = true
#define FUNCS(f) pass Lower { DRAW(0.5, float4(1, 0, 0, 0)); ADD; StencilFunc = f; StencilRef = 4; } \
    pass Same { DRAW(0.5, float4(0, 1, 0, 0)); ADD; StencilFunc = f; StencilRef = 5; } \
    pass Higher { DRAW(0.5, float4(0, 0, 1, 0)); ADD; StencilFunc = f; StencilRef = 6; }

technique FuncNever < float4 Expected = {0, 0, 0, 0}; string Script = FUNC_SCRIPT; > { FUNCS(Never) }
technique FuncLess < float4 Expected = {1, 0, 0, 0}; string Script = FUNC_SCRIPT; > { FUNCS(Less) }
technique FuncEqual < float4 Expected = {0, 1, 0, 0}; string Script = FUNC_SCRIPT; > { FUNCS(Equal) }
technique FuncLessEqual < float4 Expected = {1, 1, 0, 0}; string Script = FUNC_SCRIPT; > { FUNCS(LessEqual) }
technique FuncGreater < float4 Expected = {0, 0, 1, 0}; string Script = FUNC_SCRIPT; > { FUNCS(Greater) }
technique FuncNotEqual < float4 Expected = {1, 0, 1, 0}; string Script = FUNC_SCRIPT; > { FUNCS(NotEqual) }
technique FuncGreaterEqual < float4 Expected = {0, 1, 1, 0}; string Script = FUNC_SCRIPT; > { FUNCS(GreaterEqual) }
technique FuncAlways < float4 Expected = {1, 1, 1, 0}; string Script = FUNC_SCRIPT; > { FUNCS(Always) }

// ---- operations (red = the stored value afterwards)

technique ClearSetStencil < float Expected = 90; string Script = OP_SCRIPT(S90); > { pass Op { QUAD; } READ_STENCIL }
technique DisabledWritesNothing < float Expected = 90; string Script = OP_SCRIPT(S90); > { pass Op { QUAD; StencilPass = Zero; } READ_STENCIL }
technique OpKeepByDefault < float Expected = 90; string Script = OP_SCRIPT(S90); > { pass Op { QUAD; ON; } READ_STENCIL }
technique OpZero < float Expected = 0; string Script = OP_SCRIPT(S90); > { pass Op { QUAD; ON; StencilPass = Zero; } READ_STENCIL }
technique OpReplace < float Expected = 7; string Script = OP_SCRIPT(S90); > { pass Op { QUAD; ON; StencilPass = Replace; StencilRef = 7; } READ_STENCIL }
technique OpInvert < float Expected = 165; string Script = OP_SCRIPT(S90); > { pass Op { QUAD; ON; StencilPass = Invert; } READ_STENCIL }

// twice from 254 / 1: the saturating ops stop at 255 / 0, the others wrap
technique OpIncrSatClamps < float Expected = 255; string Script = TWICE_SCRIPT(S254); >
{ pass Op { QUAD; ON; StencilPass = IncrSat; } pass Op2 { QUAD; ON; StencilPass = IncrSat; } READ_STENCIL }
technique OpDecrSatClamps < float Expected = 0; string Script = TWICE_SCRIPT(S1); >
{ pass Op { QUAD; ON; StencilPass = DecrSat; } pass Op2 { QUAD; ON; StencilPass = DecrSat; } READ_STENCIL }
technique OpIncrWraps < float Expected = 0; string Script = TWICE_SCRIPT(S254); >
{ pass Op { QUAD; ON; StencilPass = Incr; } pass Op2 { QUAD; ON; StencilPass = Incr; } READ_STENCIL }
technique OpDecrWraps < float Expected = 255; string Script = TWICE_SCRIPT(S1); >
{ pass Op { QUAD; ON; StencilPass = Decr; } pass Op2 { QUAD; ON; StencilPass = Decr; } READ_STENCIL }

technique StencilFailOp < float Expected = 7; string Script = OP_SCRIPT(S90); >
{ pass Op { QUAD; ON; StencilFunc = Never; StencilFail = Replace; StencilZFail = Zero; StencilPass = Zero; StencilRef = 7; } READ_STENCIL }
technique StencilZFailOp < float Expected = 165; string Script = OP_SCRIPT(S90); >
{ pass Op { DRAW(0.5, float4(0, 0, 0, 0)); CullMode = None; ZEnable = true; ZFunc = Never; ON;
            StencilFail = Zero; StencilZFail = Invert; StencilPass = Zero; } READ_STENCIL }
technique StencilWriteMask < float Expected = 15; string Script = OP_SCRIPT(S0); >
{ pass Op { QUAD; ON; StencilPass = Replace; StencilRef = 255; StencilWriteMask = 0x0F; } READ_STENCIL }
// (5 & 0x0F) == (0x35 & 0x0F): the test passes and Incr makes 0x36
technique StencilReadMask < float Expected = 54; string Script = OP_SCRIPT(S53); >
{ pass Op { QUAD; ON; StencilFunc = Equal; StencilRef = 5; StencilMask = 0x0F; StencilPass = Incr; } READ_STENCIL }

// ---- two-sided stencil

technique TwoSidedClockwiseUsesStencilOps < float Expected = 7; string Script = OP_SCRIPT(S90); >
{ pass Op { QUAD; ON; TwoSidedStencilMode = true; StencilPass = Replace; CCW_StencilPass = Zero; StencilRef = 7; } READ_STENCIL }
technique TwoSidedCounterClockwiseUsesCCWOps < float Expected = 0; string Script = OP_SCRIPT(S90); >
{ pass Op { DRAW_BACK(0.5, float4(0, 0, 0, 0)); ZEnable = false; CullMode = None; ON; TwoSidedStencilMode = true;
            StencilPass = Replace; CCW_StencilPass = Zero; StencilRef = 7; } READ_STENCIL }
technique OneSidedCounterClockwiseUsesStencilOps < float Expected = 7; string Script = OP_SCRIPT(S90); >
{ pass Op { DRAW_BACK(0.5, float4(0, 0, 0, 0)); ZEnable = false; CullMode = None; ON; TwoSidedStencilMode = false;
            StencilPass = Replace; CCW_StencilPass = Zero; StencilRef = 7; } READ_STENCIL }
technique TwoSidedCCWStencilFunc < float Expected = 165; string Script = OP_SCRIPT(S90); >
{ pass Op { DRAW_BACK(0.5, float4(0, 0, 0, 0)); ZEnable = false; CullMode = None; ON; TwoSidedStencilMode = true;
            StencilFunc = Always; StencilPass = Zero; CCW_StencilFunc = Never; CCW_StencilFail = Invert; } READ_STENCIL }
