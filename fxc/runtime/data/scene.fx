/*
 * The runtime's default scene: what `ScriptExternal=color;` renders into the bound targets so
 * that post-processing effects have a picture to work on (FX Composer rendered the rest of the
 * scene there).  A sky-to-ground backdrop and the preview mesh with a checkered, lit material:
 * soft gradients, hard edges of several contrasts and a small, very bright highlight.
 */

float4x4 WorldViewProj : WorldViewProjection;
float4x4 World : World;
float4x4 WorldIT : WorldInverseTranspose;
float4x4 ViewInverse : ViewInverse;

static const float3 KeyDirection = {-0.45, -0.6, -0.66};   // the direction the light travels
static const float3 FillDirection = {0.8, -0.2, 0.5};

struct BackdropVertex
{
    float4 Position : POSITION;
    float2 UV       : TEXCOORD0;
};

BackdropVertex BackdropVS(float4 Position : POSITION, float2 UV : TEXCOORD0)
{
    BackdropVertex OUT;
    OUT.Position = float4(Position.xy, 0.0, 1.0);
    OUT.UV = UV;
    return OUT;
}

float4 BackdropPS(BackdropVertex IN) : COLOR0
{
    float3 zenith = float3(0.16, 0.30, 0.62);
    float3 horizon = float3(0.78, 0.84, 0.92);
    float3 ground = float3(0.30, 0.26, 0.22);
    float v = IN.UV.y;
    float3 sky = lerp(zenith, horizon, smoothstep(0.0, 0.62, v));
    float3 floorColor = lerp(horizon * 0.7, ground, smoothstep(0.62, 1.0, v));
    return float4(v < 0.62 ? sky : floorColor, 1.0);
}

struct ObjectVertex
{
    float4 Position : POSITION;
    float2 UV       : TEXCOORD0;
    float3 Normal   : TEXCOORD1;
    float3 View     : TEXCOORD2;
};

ObjectVertex ObjectVS(float4 Position : POSITION, float3 Normal : NORMAL, float2 UV : TEXCOORD0)
{
    ObjectVertex OUT;
    OUT.Position = mul(Position, WorldViewProj);
    OUT.UV = UV;
    OUT.Normal = mul(float4(Normal, 0.0), WorldIT).xyz;
    OUT.View = ViewInverse[3].xyz - mul(Position, World).xyz;
    return OUT;
}

float4 ObjectPS(ObjectVertex IN) : COLOR0
{
    float3 n = normalize(IN.Normal);
    float3 v = normalize(IN.View);
    float2 cell = floor(IN.UV * float2(12.0, 6.0));
    float checker = fmod(cell.x + cell.y, 2.0);
    float3 albedo = lerp(float3(0.85, 0.35, 0.12), float3(0.95, 0.88, 0.70), checker);
    float3 key = -normalize(KeyDirection);
    float3 fill = -normalize(FillDirection);
    float diffuse = saturate(dot(n, key)) + 0.35 * saturate(dot(n, fill)) + 0.12;
    float specular = pow(saturate(dot(n, normalize(key + v))), 64.0) * 2.5;
    return float4(albedo * diffuse + specular, 1.0);
}

technique Scene
{
    pass Backdrop < string Script = "Draw=Buffer;"; >
    {
        VertexShader = compile vs_3_0 BackdropVS();
        PixelShader = compile ps_3_0 BackdropPS();
        ZEnable = false;
        ZWriteEnable = false;
        CullMode = None;
    }
    pass Object < string Script = "Draw=Geometry;"; >
    {
        VertexShader = compile vs_3_0 ObjectVS();
        PixelShader = compile ps_3_0 ObjectPS();
        ZEnable = true;
        ZWriteEnable = true;
        CullMode = CCW;
    }
}
