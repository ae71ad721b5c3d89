// Texture queries and the textures OpenGL ES lacks: GetDimensions (sizes, a mip level's size, the
// number of levels: textureQueryLevels on glsl450, a uniform the runtime sets elsewhere), 1D
// textures (2D textures of height 1 on es300), integer textures (precision on es300), SampleCmp
// with an offset
Texture2D Grid;
Texture3D Volume;
TextureCube Env;
Texture1D Row;
Texture2D<int4> IntGrid;
Texture2D<uint4> UintGrid;
Texture2D ShadowMap;
SamplerState Point { Filter = MIN_MAG_MIP_POINT; };
SamplerComparisonState Less { Filter = COMPARISON_MIN_MAG_MIP_POINT; ComparisonFunc = LESS; };
texture RowTex;
sampler1D Row9 = sampler_state { Texture = <RowTex>; };

struct VSOut { float4 pos : SV_Position; float2 uv : TEXCOORD0; };

VSOut VS(float4 p : POSITION, float2 uv : TEXCOORD0) { VSOut o; o.pos = p; o.uv = uv; return o; }

float4 PS(VSOut i) : SV_Target
{
    uint w, h, levels, rw;
    Grid.GetDimensions(1, w, h, levels);
    float vw, vh, vd, vlevels;
    Volume.GetDimensions(0, vw, vh, vd, vlevels);
    uint cw, ch;
    Env.GetDimensions(cw, ch);
    Row.GetDimensions(rw);
    float4 row = Row.Sample(Point, i.uv.x) + Row.Sample(Point, i.uv.x, 1) + Row.SampleLevel(Point, i.uv.x, 1)
               + Row.SampleBias(Point, i.uv.x, 0.5) + Row.SampleGrad(Point, i.uv.x, 0.25, 0.5) + Row.Load(int2(i.pos.x, 0), -1);
    int4 n = IntGrid.Load(int3(1, 2, 0));
    uint4 u = UintGrid.Load(int3(i.pos.xy, 0));
    float lit = ShadowMap.SampleCmp(Less, i.uv, 0.5, int2(1, -1)) + ShadowMap.SampleCmpLevelZero(Less, i.uv, 0.5, int2(0, 1));
    return float4(w + h + levels, vw + vh + vd + vlevels, cw + ch + rw, lit) + row + n + u;
}

float4 PS9(float2 uv : TEXCOORD0) : COLOR
{
    return tex1D(Row9, uv.x) + tex1Dlod(Row9, float4(uv.x, 0, 0, 1)) + tex1Dbias(Row9, float4(uv.x, 0, 0, -1))
         + tex1Dproj(Row9, float4(uv.x, 0, 0, 2)) + tex1Dgrad(Row9, uv.x, ddx(uv.x), ddy(uv.x));
}

technique T10 { pass P0 { SetVertexShader(CompileShader(vs_4_0, VS())); SetPixelShader(CompileShader(ps_4_0, PS())); } }
technique T9 { pass P0 { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS9(); } }
