// Shared by the case files of the states area (docs/conformance.md, "Effect states and scripts").
//
// These cases run through fxc's runtime (fxc.runtime.runner.EffectRunner), which applies the pass
// states and runs the DXSAS Script annotations, into an A32B32G32R32F back buffer with a D24S8
// depth-stencil surface; the "quad" mesh is the runtime's full-screen quad, drawn by passes
// without a script (Draw=Geometry) and by Draw=Buffer.  `Expected` is the back buffer after one
// frame, `Expected_<T>` the render target T (a RENDERDEPTHSTENCILTARGET reads as its depth).
//
// Every case clears what it reads in its own script (the back buffer the host hands over, and
// render targets, which keep their contents from one technique to the next): CLEAR(c) clears
// colour to c, depth to 1 and stencil to 0.

float4 Black = {0, 0, 0, 0};
float DepthOne = 1;
int StencilZero = 0;

#define CLEAR(c) "ClearSetColor=" #c "; ClearSetDepth=DepthOne; ClearSetStencil=StencilZero; Clear=Color; Clear=Depth; Clear=Stencil;"

// The quad at depth z: clockwise on screen (a Direct3D front face) with mirror = 1; mirror = -1
// mirrors it in x, which makes it counter-clockwise (a back face).
struct StatesV { float4 pos : POSITION; float2 uv : TEXCOORD0; };

StatesV QuadAt(float4 p : POSITION, float2 uv : TEXCOORD0, uniform float z, uniform float mirror)
{
    StatesV o;
    o.pos = float4(p.x * mirror, p.y, z, 1);
    o.uv = uv;
    return o;
}

// The quad tilted in depth: z = z0 + dz * x, x = -1 .. 1 from the left edge to the right one.
StatesV Sloped(float4 p : POSITION, float2 uv : TEXCOORD0, uniform float z0, uniform float dz)
{
    StatesV o;
    o.pos = float4(p.x, p.y, z0 + dz * p.x, 1);
    o.uv = uv;
    return o;
}

float4 Flat(uniform float4 c) : COLOR { return c; }

struct StatesTwo { float4 c0 : COLOR0; float4 c1 : COLOR1; };
StatesTwo FlatTwo(uniform float4 a, uniform float4 b) { StatesTwo o; o.c0 = a; o.c1 = b; return o; }

float4 UV(StatesV i) : COLOR { return float4(i.uv, 0, 1); }

// Direct3D 10: the same, as vs_4_0 / ps_4_0.
struct StatesV4 { float4 pos : SV_Position; float2 uv : TEXCOORD0; };

StatesV4 QuadAt4(float4 p : POSITION, float2 uv : TEXCOORD0, uniform float z, uniform float mirror)
{
    StatesV4 o;
    o.pos = float4(p.x * mirror, p.y, z, 1);
    o.uv = uv;
    return o;
}

float4 Flat4(uniform float4 c) : SV_Target { return c; }

// DRAW(z, c): the quad, clockwise, at depth z in colour c; DRAW_BACK: counter-clockwise.
#define DRAW(z, c) VertexShader = compile vs_3_0 QuadAt(z, 1); PixelShader = compile ps_3_0 Flat(c)
#define DRAW_BACK(z, c) VertexShader = compile vs_3_0 QuadAt(z, -1); PixelShader = compile ps_3_0 Flat(c)
#define DRAW10(z, c) SetVertexShader(CompileShader(vs_4_0, QuadAt4(z, 1))); SetGeometryShader(NULL); SetPixelShader(CompileShader(ps_4_0, Flat4(c)))
#define DRAW10_BACK(z, c) SetVertexShader(CompileShader(vs_4_0, QuadAt4(z, -1))); SetGeometryShader(NULL); SetPixelShader(CompileShader(ps_4_0, Flat4(c)))

// Reading the stencil buffer back: pass Rn adds 2^n to red where bit n of the stored value is
// set ((StencilRef & StencilMask) == (stored & StencilMask) with ref = mask = 2^n), so red ends
// as the stored value when the back buffer was cleared to 0.  Clockwise quads, no depth test.
#define READ_BIT(n, bit) pass R##n { DRAW(0.5, float4(bit, 0, 0, 0)); ZEnable = false; CullMode = None; \
    AlphaBlendEnable = true; SrcBlend = One; DestBlend = One; BlendOp = Add; StencilEnable = true; \
    TwoSidedStencilMode = false; StencilFunc = Equal; StencilRef = bit; StencilMask = bit; \
    StencilFail = Keep; StencilZFail = Keep; StencilPass = Keep; }
#define READ_STENCIL READ_BIT(0, 1) READ_BIT(1, 2) READ_BIT(2, 4) READ_BIT(3, 8) READ_BIT(4, 16) \
    READ_BIT(5, 32) READ_BIT(6, 64) READ_BIT(7, 128)
#define READ_PASSES "Pass=R0; Pass=R1; Pass=R2; Pass=R3; Pass=R4; Pass=R5; Pass=R6; Pass=R7;"
