// Comparisons, logical operators and ?: on vectors: per component (Microsoft, "Operators":
// "HLSL operations are performed on a per-component basis"; comparison operators return a bool
// vector; && and || on vectors are component-wise and, unlike C, do not short-circuit in
// shader models up to 5; ?: on vectors selects per component).
#include "../conformance.fxh"

float4 P = {1, 2, 3, 4};
float4 Q = {4, 2, 1, 4};
int4 I = {-1, 0, 1, 2};
bool4 T = {true, false, true, false};
bool4 S = {true, true, false, false};
float Zero = 0;

float4 Less() : COLOR { return P < Q; }
technique Less < float4 Expected = {1, 0, 0, 0}; > { pass { PS3(Less); } }

float4 LessEqual() : COLOR { return P <= Q; }
technique LessEqual < float4 Expected = {1, 1, 0, 1}; > { pass { PS3(LessEqual); } }

float4 Greater() : COLOR { return P > Q; }
technique Greater < float4 Expected = {0, 0, 1, 0}; > { pass { PS3(Greater); } }

float4 GreaterEqual() : COLOR { return P >= Q; }
technique GreaterEqual < float4 Expected = {0, 1, 1, 1}; > { pass { PS3(GreaterEqual); } }

float4 Equal() : COLOR { return P == Q; }
technique Equal < float4 Expected = {0, 1, 0, 1}; > { pass { PS3(Equal); } }

float4 NotEqual() : COLOR { return P != Q; }
technique NotEqual < float4 Expected = {1, 0, 1, 0}; > { pass { PS3(NotEqual); } }

float4 CompareWithScalar() : COLOR { return P > 2.5; }
technique CompareWithScalar < float4 Expected = {0, 0, 1, 1}; > { pass { PS3(CompareWithScalar); } }

float4 CompareInts() : SV_Target { return float4(I < 0) + 2 * float4(I >= 1); }
technique CompareInts < float4 Expected = {1, 0, 2, 2}; > { pass { PS4(CompareInts); } }

float4 NanComparesFalse() : SV_Target { float n = Zero / Zero; return float4(n < 1, n > 1, n == n, n != n); }
technique NanComparesFalse < float4 Expected = {0, 0, 0, 1}; > { pass { PS4(NanComparesFalse); } }

float4 SelectVectors() : COLOR { return P > Q ? P : Q * 10; }
technique SelectVectors < float4 Expected = {40, 20, 3, 40}; > { pass { PS3(SelectVectors); } }

float4 SelectBoolVector() : COLOR { return T ? float4(1, 2, 3, 4) : float4(5, 6, 7, 8); }
technique SelectBoolVector < float4 Expected = {1, 6, 3, 8}; > { pass { PS3(SelectBoolVector); } }

float4 SelectScalarCondition() : COLOR { return P.x < Q.x ? P : Q; }
technique SelectScalarCondition < float4 Expected = {1, 2, 3, 4}; > { pass { PS3(SelectScalarCondition); } }

float4 SelectScalarBranches() : COLOR { return (P >= 3) ? 1.0 : -1.0; }
technique SelectScalarBranches < float4 Expected = {-1, -1, 1, 1}; > { pass { PS3(SelectScalarBranches); } }

float4 SelectNested() : COLOR { return P < 2 ? 0 : P < 4 ? 1 : 2; }
technique SelectNested < float4 Expected = {0, 1, 1, 2}; > { pass { PS3(SelectNested); } }

float4 SelectInts() : SV_Target { int4 r = I > 0 ? I * 10 : -I; return r; }
technique SelectInts < float4 Expected = {1, 0, 10, 20}; > { pass { PS4(SelectInts); } }

float4 AndVectors() : COLOR { return T && S; }
technique AndVectors < float4 Expected = {1, 0, 0, 0}; > { pass { PS3(AndVectors); } }

float4 OrVectors() : COLOR { return T || S; }
technique OrVectors < float4 Expected = {1, 1, 1, 0}; > { pass { PS3(OrVectors); } }

float4 NotVector() : COLOR { return !T; }
technique NotVector < float4 Expected = {0, 1, 0, 1}; > { pass { PS3(NotVector); } }

float4 LogicalOnFloats() : COLOR { float4 a = float4(0, 0.5, -1, 0); float4 b = float4(2, 0, 3, 0); return (a && b) + 2 * (a || b); }
technique LogicalOnFloats < float4 Expected = {2, 2, 3, 0}; > { pass { PS3(LogicalOnFloats); } }

float4 LogicalScalars() : COLOR { bool a = P.x > 0; bool b = Q.z > 3; return float4(a && b, a || b, !a, a != b); }
technique LogicalScalars < float4 Expected = {0, 1, 0, 1}; > { pass { PS3(LogicalScalars); } }

float4 MixedComparisonChain() : COLOR { return (P == Q) || (P > 3); }
technique MixedComparisonChain < float4 Expected = {0, 1, 0, 1}; > { pass { PS3(MixedComparisonChain); } }

float4 BoolVectorToFloatArithmetic() : COLOR { return (P < Q) * 5 + (P > Q) * 7; }
technique BoolVectorToFloatArithmetic < float4 Expected = {5, 0, 7, 0}; > { pass { PS3(BoolVectorToFloatArithmetic); } }
