// A sampler whose name is also an address-mode name: in a state assignment the value is the
// enumeration (D3DTADDRESS_CLAMP), not the parameter (Microsoft, "Sampler Type (DirectX HLSL)":
// the state values are the D3DTEXTUREADDRESS names).  Texels as in dx9.fx.
#include "../conformance.fxh"

texture Grid;
float One = 1;
sampler2D Clamp = sampler_state { Texture = <Grid>; AddressU = Wrap; AddressV = Wrap; };
sampler2D NamedLikeAMode = sampler_state { Texture = <Grid>; AddressU = Clamp; AddressV = Clamp; };
float4 StateValueNamedLikeASampler() : COLOR { return tex2D(NamedLikeAMode, float2(1.3, 1.3) * One); }
technique StateValueNamedLikeASampler < float4 Expected = {3, 3, 0, 1}; >
{ pass { PS3(StateValueNamedLikeASampler); } }
