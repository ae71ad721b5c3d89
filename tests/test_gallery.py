"""fxc gallery (the main job), fxc info and the fxc.render API, end to end."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
from PIL import Image

import fxc
from fxc.cli import main

ROOT = Path(__file__).resolve().parents[1]


def test_gallery_writes_pngs_a_contact_sheet_and_an_index(tmp_path, capsys):
    effects = tmp_path / "effects"
    shutil.copytree(ROOT / "effects", effects)
    for f in effects.glob("*.fx"):
        if f.stem not in ("per_pixel_lighting", "pp_grayscale"):
            f.unlink()
    (effects / "broken.fx").write_text("float4 PS() : COLOR { return undefined_name; }\n"
                                       "technique T { pass P { PixelShader = compile ps_3_0 PS(); } }\n")
    out = tmp_path / "gallery"
    assert main(["gallery", str(effects), "-o", str(out), "--size", "64x64"]) == 1  # one effect is broken
    err = capsys.readouterr().err
    assert "broken.fx" in err and "undefined_name" in err and "6 of 6 techniques rendered" in err
    pngs = sorted(p.name for p in out.glob("*.png"))
    assert "per_pixel_lighting.PerPixelPhong.png" in pngs and "pp_grayscale.LumaYIQ.png" in pngs
    assert "contact_sheet.png" in pngs and len(pngs) == 7
    assert Image.open(out / "per_pixel_lighting.PerPixelPhong.png").size == (64, 64)
    index = (out / "index.html").read_text()
    for text in ("PerVertexPhong", "pass p0", "#version 330", "UIName", "broken.fx", "undefined_name",
                 "contact_sheet.png"):
        assert text in index, text


def test_info_lists_techniques_passes_parameters_and_textures(capsys):
    assert main(["info", str(ROOT / "effects" / "bloom.fx")]) == 0
    out = capsys.readouterr().out
    assert "  Bloom    Script: RenderColorTarget0=SceneTexture;" in out
    assert "pass DownSample: QuadVS / DownSamplePS  [ZEnable=false" in out
    assert "float BloomThreshold = 0.6  UIName='Bright-Pass Threshold', UIWidget='slider', UIMin=0, UIMax=0.99" in out
    assert "texture DownTexture : RENDERCOLORTARGET  Format='A8R8G8B8', ViewportRatio={0.25, 0.25}" in out
    assert main(["info", "--json", str(ROOT / "effects" / "bloom.fx")]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [t["name"] for t in doc["techniques"]] == ["Bloom", "BloomOnly"]
    assert {t["name"] for t in doc["textures"]} >= {"PhotoTexture", "SceneTexture", "SceneDepth"}


def test_fxc_render_returns_rgba_rows_top_first():
    img = fxc.render(str(ROOT / "effects" / "procedural_square.fx"), "TiledSquares", size=(40, 30), mesh="quad",
                     params={"Tiles": 2.0})
    assert img.shape == (30, 40, 4) and img.dtype == np.uint8
    assert img[..., :3].std() > 20
