// Passes without a vertex shader: Direct3D 9's fixed-function vertex processing feeds the pixel
// shader, and fxc writes the vertex shader (fxc/lower/fixed_function.py).

// the SpriteBatch effect of XNA / MonoGame: the transforms come from the host (WORLD, VIEW, PROJECTION)
sampler TextureSampler : register(s0);

float4 SpritePS(float4 color : COLOR0, float2 uv : TEXCOORD0) : COLOR0
{
    return tex2D(TextureSampler, uv) * color;
}

technique Sprite { pass P0 { PixelShader = compile ps_2_0 SpritePS(); } }

// the transforms from the pass's states: a parameter (its uniform is declared row_major as the
// parameter is) and a constant, the view from the host; both colours, two coordinate sets, unlit
row_major float4x4 Placement : World;
static const float4x4 Flat = { 1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 0.5, 0,  0, 0, 0.5, 1 };

float4 GlowPS(float4 diffuse : COLOR0, float4 specular : COLOR1, float2 uv : TEXCOORD0,
              float2 detail : TEXCOORD1) : COLOR0
{
    return tex2D(TextureSampler, uv) * tex2D(TextureSampler, detail) * diffuse + specular;
}

technique Placed
{
    pass P0
    {
        Lighting = FALSE;
        WorldTransform[0] = (Placement);
        ProjectionTransform = (Flat);
        PixelShader = compile ps_2_0 GlowPS();
    }
}
