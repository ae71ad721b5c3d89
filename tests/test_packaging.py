"""The wheel is a real, self-contained install: grammar inside, `fxc` on PATH, any cwd."""

from __future__ import annotations

import subprocess
import sys
import venv
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_wheel_installs_and_checks_from_another_directory(tmp_path):
    dist = tmp_path / "dist"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "-w", str(dist), str(ROOT)],
                   check=True, timeout=600)
    (wheel,) = dist.glob("fxc-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert "fxc/grammar/fx.lark" in names
    assert not any(n.startswith(("tests/", "effects/")) for n in names)

    env_dir = tmp_path / "venv"
    # the runtime dependencies come from this interpreter's site-packages; fxc itself from the wheel
    venv.create(env_dir, with_pip=True, system_site_packages=True)
    py = env_dir / "bin" / "python"
    subprocess.run([str(py), "-m", "pip", "install", "--no-deps", "--quiet", str(wheel)], check=True, timeout=600)

    work = tmp_path / "elsewhere"
    work.mkdir()
    (work / "shader.fx").write_text(
        "void VS(float4 p : POSITION, inout float2 uv : TEXCOORD0, out float4 o : POSITION) { o = p; }\n"
        "float4 PS(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0, 1); }\n"
        "technique T { pass P0 { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }\n")
    (work / "broken.fx").write_text("float4 x = ;\n")
    where = subprocess.run([str(py), "-c", "import fxc; print(fxc.__file__)"], cwd=work,
                           capture_output=True, text=True, check=True)
    assert str(env_dir) in where.stdout
    fxc = env_dir / "bin" / "fxc"
    ok = subprocess.run([str(fxc), "check", "shader.fx"], cwd=work, capture_output=True, text=True)
    assert (ok.returncode, ok.stderr) == (0, "")
    bad = subprocess.run([str(fxc), "check", "broken.fx"], cwd=work, capture_output=True, text=True)
    assert bad.returncode == 1
    assert bad.stderr.startswith("broken.fx:1:12: error: unexpected ';', expected an expression")
