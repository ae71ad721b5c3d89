// Integer and bool matrices as arrays of rows (GLSL has none), and writes through matrix
// swizzles: one helper per operation and type, each operand evaluated once.
int3x2 Counts = {1, 2, 3, 4, 5, 6};
float2x2 Weights = {0.5, 1.5, 2.5, 3.5};

struct VOut { float4 pos : SV_Position; float2 uv : TEXCOORD0; };

VOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VOut o; o.pos = p; o.uv = uv; return o; }

void Bump(inout float2 r) { r += 1; }

float4 PS(float2 uv : TEXCOORD0) : SV_Target
{
    int3x2 c = Counts * 2 - int3x2(uv.x, 0, 1, 1, 2, uv.y);
    int2x2 q = (int2x2)c / 3;
    bool2x2 big = Weights > 2;
    float2x2 w = big ? Weights : -Weights;
    w._m00_m11 += float2(q[0].x, q[1].y);
    Bump(w._12_21);
    int2 v = mul(int3(1, 2, 3), c);
    return float4(w[0] + w[1], v) + any(!big);
}

technique T { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetPixelShader(CompileShader(ps_4_0, PS())); } }
