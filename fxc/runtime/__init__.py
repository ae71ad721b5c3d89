"""The runtime: runs an effect's techniques with moderngl, as FX Composer's viewport did.

It reads only what the compiler produced (GLSL, reflection, the effect model).  numpy and
moderngl are imported here, never by `fxc check` or `fxc compile`.
"""
