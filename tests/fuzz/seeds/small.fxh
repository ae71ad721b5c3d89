#pragma once
#define SCALE 2
float4x4 WorldViewProj : WORLDVIEWPROJECTION;
