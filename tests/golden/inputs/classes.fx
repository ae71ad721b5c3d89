// Classes, interfaces and methods: a method is a function taking the object first (in, or inout
// when it writes a field); an interface call is linked to the class the pass binds.
interface ILight { float3 Shade(float3 n); };
class DirLight : ILight {
    float3 dir;
    float3 color;
    float3 Shade(float3 n) { return color * saturate(dot(n, this.dir)); }
};
class Ambient : ILight {
    float3 color;
    float3 Shade(float3 n) { return color; }
};
struct Accumulator {
    float3 sum;
    void Add(float3 x) { sum += x; }
};
DirLight g_sun;
Ambient g_sky;
ILight g_light;

void VS(float4 p : POSITION, float3 n : NORMAL, out float4 o : SV_Position, out float3 on : NORMAL)
{
    o = p;
    on = n;
}

float4 PS(float3 n : NORMAL) : SV_Target
{
    Accumulator acc;
    acc.sum = 0;
    acc.Add(g_light.Shade(normalize(n)));
    acc.Add(g_sky.Shade(n));
    return float4(acc.sum, 1);
}

technique11 Sun { pass P {
    SetVertexShader(CompileShader(vs_5_0, VS()));
    SetPixelShader(BindInterfaces(CompileShader(ps_5_0, PS()), g_sun));
} }
technique11 Sky { pass P {
    SetVertexShader(CompileShader(vs_5_0, VS()));
    SetPixelShader(BindInterfaces(CompileShader(ps_5_0, PS()), g_sky));
} }
