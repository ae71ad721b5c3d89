"""Golden renders: every technique of every demo effect, rendered on Mesa and compared with the
committed PNG in tests/golden/renders/ (refresh with `pytest --update-goldens`, then look at every
changed image before committing it).

Tolerance: rasterisers and libm differ in the last bits, so a render matches when its mean
absolute difference is at most 0.75/255 per channel and no more than 0.5 % of its pixels differ
by more than 24/255 in any channel.  Independently of the golden, a render fails when it holds a
NaN or an infinity (the back buffer is float for this test), when it is uniform, or when it is
only the runtime's background.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from fxc.runtime.context import create_context
from fxc.runtime.runner import EffectRunner

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "golden" / "renders"
SIZE = (128, 128)
BACKGROUND = np.array([0.2, 0.2, 0.25])
MEAN_TOLERANCE, PIXEL_TOLERANCE, PIXEL_FRACTION = 0.75, 24, 0.005


def _cases():
    from fxc.pipeline import parse_file

    out = []
    for path in sorted((ROOT / "effects").glob("*.fx")):
        unit = parse_file(str(path)).unit
        names = [d.name for d in unit.decls if type(d).__name__ == "Technique"]
        out += [pytest.param(path, t, id=f"{path.stem}.{t}") for t in names]
    return out


@pytest.fixture(scope="module")
def ctx():
    return create_context()


@pytest.mark.parametrize("path,technique", _cases())
def test_technique_matches_its_golden_render(path, technique, ctx, request):
    runner = EffectRunner(str(path), size=SIZE, ctx=ctx, back_format="A32B32G32R32F")
    try:
        frame = runner.render(technique)
    finally:
        runner.release()
    hdr = frame.hdr
    assert np.isfinite(hdr).all(), f"{np.count_nonzero(~np.isfinite(hdr))} components are NaN or infinite"
    rgb = np.clip(hdr[..., :3], 0, 1)
    assert rgb.std(axis=(0, 1)).max() > 0.01, "the render is uniform"
    assert (np.abs(rgb - BACKGROUND).max(axis=2) > 0.02).mean() > 0.05, "the render is only the background"
    golden = GOLDEN / f"{path.stem}.{technique}.png"
    if request.config.getoption("--update-goldens"):
        GOLDEN.mkdir(parents=True, exist_ok=True)
        Image.fromarray(frame.image, "RGBA").save(golden)
    assert golden.exists(), f"no golden render {golden.relative_to(ROOT)}; run pytest --update-goldens and look at it"
    want = np.asarray(Image.open(golden).convert("RGBA"), "f8")
    got = frame.image.astype("f8")
    diff = np.abs(got - want)
    assert diff.mean() <= MEAN_TOLERANCE, f"mean difference {diff.mean():.3f}/255"
    assert (diff.max(axis=2) > PIXEL_TOLERANCE).mean() <= PIXEL_FRACTION, \
        f"{(diff.max(axis=2) > PIXEL_TOLERANCE).mean() * 100:.2f}% of the pixels differ by more than {PIXEL_TOLERANCE}/255"
