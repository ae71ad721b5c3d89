"""glslangValidator without its launcher.  The cmeel wheels install a Python launcher that starts
an interpreter for every call (about 80 ms); the suite calls glslang about a thousand times, so it
runs the wheel's binary directly with the library path the launcher would set, and falls back to
`fxc.backend.spirv.find_tool` (the launcher, or PATH) when that does not work."""

from __future__ import annotations

import functools
import os
import subprocess
import tempfile
from pathlib import Path

from ..backend import STAGE_EXT


@functools.cache
def command(name: str) -> tuple[str, dict | None]:
    """(executable, environment or None) for a glslang / SPIRV-Tools program."""
    try:
        import cmeel  # noqa: F401  (the wheels' runtime; its prefix holds the binaries)

        prefix = Path(cmeel.__file__).resolve().parent.parent / "cmeel.prefix"
        exe = prefix / "bin" / name
        if exe.is_file():
            env = dict(os.environ)
            lib = str(prefix / "lib")
            env["LD_LIBRARY_PATH"] = lib + (os.pathsep + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
            probe = subprocess.run([str(exe), "--version"], capture_output=True, env=env, timeout=30)
            if probe.returncode == 0:
                return str(exe), env
    except (ImportError, OSError, subprocess.SubprocessError):
        pass
    from ..backend.spirv import find_tool

    return find_tool(name), None


def run(name: str, args: list[str], cwd: str | None = None) -> subprocess.CompletedProcess:
    exe, env = command(name)
    return subprocess.run([exe, *args], capture_output=True, text=True, cwd=cwd, env=env)


def compile_glsl(source: str, stage: str, target_env: str = "vulkan1.0") -> tuple[bytes | None, str]:
    """SPIR-V of a GLSL shader (as fxc.backend.spirv.compile_glsl, faster)."""
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / f"shader.{STAGE_EXT[stage]}"
        out = Path(tmp) / "shader.spv"
        src.write_text(source)
        env_flag = ["--target-env", target_env] if target_env.startswith("vulkan") else ["-G"]
        r = run("glslangValidator", [*env_flag, str(src), "-o", str(out)], cwd=tmp)
        if r.returncode != 0 or not out.exists():
            return None, r.stdout + r.stderr
        return out.read_bytes(), r.stdout


def check_glsl(source: str, stage: str) -> tuple[bool, str]:
    """glslangValidator's verdict on a GLSL shader of any dialect (as fxc.backend.spirv.check_glsl)."""
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / f"shader.{STAGE_EXT[stage]}"
        src.write_text(source)
        flags = ["-V"] if source.startswith("#version 450") else []
        r = run("glslangValidator", [*flags, str(src)], cwd=tmp)
        return r.returncode == 0, r.stdout + r.stderr
