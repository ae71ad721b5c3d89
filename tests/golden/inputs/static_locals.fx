// Static locals: private globals of the shader named fxc_<k>_<name> (apart from the user's names,
// even one spelled like them, and from each other), set once at the start of main (zero without
// an initialiser) after the static globals declared before them; each stage has its own
float Gain = 2;
float fxc_1_n = 5;              // a user name in fxc's prefix: renamed, never one of fxc's
static float n = 100;           // a static global of the name the functions' statics use

struct Acc { float sum; int count; };

float Tick() { static float n; n += 1; return n; }

float Scaled()
{
    static float n = Gain * 3;  // reads a parameter: set in main
    static float _n[3];         // GLSL reserves `__`: fxc_<k>__n would be no name
    static Acc acc;
    const int k = 2;
    static int fromConst = k * 4;
    _n[1] += n;
    acc.sum += _n[1];
    acc.count += fromConst;
    return acc.sum + acc.count + n;
}

float4 VS(float4 p : POSITION) : POSITION { return p * Tick() + fxc_1_n; }
float4 PS() : COLOR { static const float half_ = 0.5; return float4(Tick(), Tick(), Scaled(), n) * half_; }

technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
