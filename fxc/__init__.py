"""fxc: compile and run Direct3D / FX Composer effect files."""

__version__ = "0.1.0"


def render(path, technique=None, size=(512, 512), mesh="sphere", params=None, time=0.0):
    """One frame of an effect's technique (default: the one its Script picks, else the first) as
    an RGBA uint8 numpy array, row 0 at the top.  For many frames without rebuilding programs,
    use fxc.runtime.runner.EffectRunner.  (Imported here lazily: `fxc compile` never loads numpy.)"""
    from .runtime.runner import render as _render

    return _render(path, technique, size=size, mesh=mesh, params=params, time=time)
