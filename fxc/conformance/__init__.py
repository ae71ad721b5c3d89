"""The conformance suite: HLSL semantics proven on the GL driver.

Cases are small effect files (``tests/conformance/<area>/*.fx`` in a checkout, shipped in the wheel
as ``fxc/conformance/data``); each technique is one case whose annotations hold the values
Microsoft's documentation says the shader computes.  ``runner`` compiles the cases with fxc for a
target, renders them on the current GL driver (``gl``), compares, and asks glslang's HLSL front end
for a second opinion (``glslang``); ``report`` prints and writes the table.  ``fxc conformance``
is the command; ``docs/conformance.md`` the manual.

numpy, moderngl and PyOpenGL are imported only inside this package, never by ``fxc compile`` or
``fxc check``.
"""

AREAS = ("literals", "operators", "intrinsics", "swizzles", "matrices", "functions", "control",
         "textures", "semantics")
