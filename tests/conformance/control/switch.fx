// switch (ps_4_0): case labels, fallthrough from one case into the next, default anywhere,
// break, nested switch, switch in a loop.  Microsoft, "switch Statement": as in C.
#include "../conformance.fxh"

int Zero = 0;
int One = 1;
int Two = 2;
int Five = 5;

float4 SwitchSelects() : SV_Target { float r = 0; switch (Two) { case 1: r = 10; break; case 2: r = 20; break; default: r = -1; break; } return float4(r, 0, 0, 0); }
technique SwitchSelects < float4 Expected = {20, 0, 0, 0}; > { pass { PS4(SwitchSelects); } }

float4 SwitchFallthrough() : SV_Target { float r = 0; switch (One) { case 0: r = 10; break; case 1: r += 1; case 2: r += 2; break; default: r = -1; } return float4(r, 0, 0, 0); }
technique SwitchFallthrough < float4 Expected = {3, 0, 0, 0}; > { pass { PS4(SwitchFallthrough); } }

float4 SwitchSharedLabels() : SV_Target { float4 r = 0; [unroll] for (int i = 0; i < 4; i++) { switch (i) { case 0: case 2: r[i] = 5; break; case 1: case 3: r[i] = 7; break; } } return r; }
technique SwitchSharedLabels < float4 Expected = {5, 7, 5, 7}; > { pass { PS4(SwitchSharedLabels); } }

float4 SwitchDefault() : SV_Target { float r = 0; switch (Five) { case 0: r = 1; break; default: r = 9; break; case 1: r = 2; break; } return float4(r, 0, 0, 0); }
technique SwitchDefault < float4 Expected = {9, 0, 0, 0}; > { pass { PS4(SwitchDefault); } }

float4 SwitchDefaultFallsThrough() : SV_Target { float r = 0; switch (Five) { default: r += 1; case 3: r += 10; break; case 4: r = 100; } return float4(r, 0, 0, 0); }
technique SwitchDefaultFallsThrough < float4 Expected = {11, 0, 0, 0}; > { pass { PS4(SwitchDefaultFallsThrough); } }

float4 SwitchNoMatchNoDefault() : SV_Target { float r = 4; switch (Five) { case 0: r = 1; break; case 1: r = 2; break; } return float4(r, 0, 0, 0); }
technique SwitchNoMatchNoDefault < float4 Expected = {4, 0, 0, 0}; > { pass { PS4(SwitchNoMatchNoDefault); } }

float4 SwitchNegativeLabel() : SV_Target { float r = 0; switch (Zero - Two) { case -2: r = 6; break; case 2: r = 7; break; } return float4(r, 0, 0, 0); }
technique SwitchNegativeLabel < float4 Expected = {6, 0, 0, 0}; > { pass { PS4(SwitchNegativeLabel); } }

float4 SwitchInLoop() : SV_Target { float s = 0; for (int i = 0; i < 5; i++) { switch (i) { case 1: continue; case 3: s += 100; break; default: s += 1; } s += 0.5; } return float4(s, 0, 0, 0); }
technique SwitchInLoop < float4 Expected = {105, 0, 0, 0}; > { pass { PS4(SwitchInLoop); } }

float4 NestedSwitch() : SV_Target { float r = 0; switch (One) { case 1: switch (Two) { case 2: r = 12; break; default: r = 10; } r += 0.5; break; default: r = -1; } return float4(r, 0, 0, 0); }
technique NestedSwitch < float4 Expected = {12.5, 0, 0, 0}; > { pass { PS4(NestedSwitch); } }

float4 SwitchOnUint() : SV_Target { uint u = (uint)Five + 4000000000u; float r = 0; switch (u) { case 4000000005u: r = 1; break; default: r = 2; } return float4(r, 0, 0, 0); }
technique SwitchOnUint < float4 Expected = {1, 0, 0, 0}; > { pass { PS4(SwitchOnUint); } }

float4 SwitchReturn() : SV_Target { switch (Two) { case 2: return float4(2, 2, 2, 2); default: break; } return 0; }
technique SwitchReturn < float4 Expected = {2, 2, 2, 2}; > { pass { PS4(SwitchReturn); } }
