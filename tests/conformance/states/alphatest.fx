// The Direct3D 9 alpha test.  Microsoft, "D3DRENDERSTATETYPE": AlphaTestEnable (default FALSE)
// accepts or rejects a pixel by comparing its alpha with AlphaRef (default 0; "an 8-bit value
// placed in the low 8 bits", 0x00 .. 0xFF, so alpha against AlphaRef / 255) by AlphaFunc
// (D3DCMPFUNC, default ALWAYS: "accept the new pixel if its value is ..." the reference).
// The test reads the alpha written to COLOR0 and keeps or discards the whole pixel, every target.
// Passes Low, Same and High draw alpha 0.25, 128 / 255 and 0.75 against AlphaRef = 0x80 and add
// red, green and blue where the test accepts them.
#include "states.fxh"

#define ADD ZEnable = false; AlphaBlendEnable = true; SrcBlend = One; DestBlend = One
#define TESTS(f) pass Low { DRAW(0.5, float4(1, 0, 0, 0.25)); ADD; AlphaTestEnable = true; AlphaRef = 0x80; AlphaFunc = f; } \
    pass Same { DRAW(0.5, float4(0, 1, 0, 0.50196078431372549)); ADD; AlphaTestEnable = true; AlphaRef = 0x80; AlphaFunc = f; } \
    pass High { DRAW(0.5, float4(0, 0, 1, 0.75)); ADD; AlphaTestEnable = true; AlphaRef = 0x80; AlphaFunc = f; }
#define TEST_SCRIPT CLEAR(Black) "Pass=Low; Pass=Same; Pass=High;"

technique AlphaFuncNever < float3 Expected = {0, 0, 0}; string Script = TEST_SCRIPT; > { TESTS(Never) }
technique AlphaFuncLess < float3 Expected = {1, 0, 0}; string Script = TEST_SCRIPT; > { TESTS(Less) }
technique AlphaFuncEqual < float3 Expected = {0, 1, 0}; string Script = TEST_SCRIPT; > { TESTS(Equal) }
technique AlphaFuncLessEqual < float3 Expected = {1, 1, 0}; string Script = TEST_SCRIPT; > { TESTS(LessEqual) }
technique AlphaFuncGreater < float3 Expected = {0, 0, 1}; string Script = TEST_SCRIPT; > { TESTS(Greater) }
technique AlphaFuncNotEqual < float3 Expected = {1, 0, 1}; string Script = TEST_SCRIPT; > { TESTS(NotEqual) }
technique AlphaFuncGreaterEqual < float3 Expected = {0, 1, 1}; string Script = TEST_SCRIPT; > { TESTS(GreaterEqual) }
technique AlphaFuncAlways < float3 Expected = {1, 1, 1}; string Script = TEST_SCRIPT; > { TESTS(Always) }

technique AlphaTestOffByDefault < float3 Expected = {1, 1, 1}; string Script = TEST_SCRIPT; >
{
    pass Low { DRAW(0.5, float4(1, 0, 0, 0.25)); ADD; AlphaRef = 0x80; AlphaFunc = Never; }
    pass Same { DRAW(0.5, float4(0, 1, 0, 0.50196078431372549)); ADD; AlphaRef = 0x80; AlphaFunc = Never; }
    pass High { DRAW(0.5, float4(0, 0, 1, 0.75)); ADD; AlphaRef = 0x80; AlphaFunc = Never; }
}

technique AlphaFuncDefaultIsAlways < float3 Expected = {1, 1, 1}; string Script = TEST_SCRIPT; >
{
    pass Low { DRAW(0.5, float4(1, 0, 0, 0.25)); ADD; AlphaTestEnable = true; AlphaRef = 0x80; }
    pass Same { DRAW(0.5, float4(0, 1, 0, 0.50196078431372549)); ADD; AlphaTestEnable = true; AlphaRef = 0x80; }
    pass High { DRAW(0.5, float4(0, 0, 1, 0.75)); ADD; AlphaTestEnable = true; AlphaRef = 0x80; }
}

texture T0 : RENDERCOLORTARGET < int2 Dimensions = {1, 1}; string Format = "A32B32G32R32F"; >;
texture T1 : RENDERCOLORTARGET < int2 Dimensions = {1, 1}; string Format = "A32B32G32R32F"; >;
float4 Dest = {0.25, 0.5, 0.125, 0.25};

// COLOR0's alpha 0.25 fails Greater than 0x80: neither target is written (COLOR1's alpha is 1)
technique AlphaTestDiscardsEveryTarget < float4 Expected_T0 = {0.25, 0.5, 0.125, 0.25}; float4 Expected_T1 = {0.25, 0.5, 0.125, 0.25};
    string Script = "RenderColorTarget0=T0; RenderColorTarget1=T1; ClearSetColor=Dest; Clear=Color0; Clear=Color1; Pass=P;"; >
{ pass P { VertexShader = compile vs_3_0 QuadAt(0.5, 1); PixelShader = compile ps_3_0 FlatTwo(float4(1, 1, 1, 0.25), float4(1, 1, 1, 1));
           ZEnable = false; AlphaTestEnable = true; AlphaFunc = Greater; AlphaRef = 0x80; } }
