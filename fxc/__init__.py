"""fxc: compile and run Direct3D / FX Composer effect files."""

__version__ = "0.1.0"
