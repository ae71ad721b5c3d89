"""Back ends: GLSL dialects, SPIR-V through glslang, reflection."""
