"""The parser's LALR table cache: made from Lark when missing or broken, read without Lark otherwise,
and the same table Lark computes."""

from __future__ import annotations

import json
import marshal
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

PROBE = """
import json, sys
from fxc.pipeline import check_source
r = check_source(sys.argv[1], "t.fx")
print(json.dumps({"ok": r.ok, "messages": [d.message for d in r.diags], "lark": "lark" in sys.modules}))
"""

GOOD = ("float4 VS(float4 p : POSITION) : POSITION { return p; }\n"
        "float4 PS() : COLOR { return float4(1, 0, 0, 1); }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = compile ps_2_0 PS(); } }\n")


def run(source: str, cache: Path) -> dict:
    env = dict(os.environ, XDG_CACHE_HOME=str(cache), PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-c", PROBE, source], env=env, capture_output=True, text=True, check=True)
    return json.loads(r.stdout.strip().splitlines()[-1])


def test_cache_is_made_then_used_without_lark(tmp_path):
    first = run(GOOD, tmp_path)
    assert first["ok"], first
    files = list((tmp_path / "fxc").glob("lalr-*.marshal"))
    assert len(files) == 1
    second = run(GOOD, tmp_path)
    assert second["ok"] and not second["lark"], second


def test_broken_cache_is_made_again(tmp_path):
    run(GOOD, tmp_path)
    (path,) = (tmp_path / "fxc").glob("lalr-*.marshal")
    path.write_bytes(b"\x00not marshal data")
    again = run(GOOD, tmp_path)
    assert again["ok"], again
    assert isinstance(marshal.loads(path.read_bytes()), dict)


def test_unwritable_cache_is_no_error(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("a file where the cache directory would go")
    assert run(GOOD, blocker)["ok"]


def test_syntax_errors_still_come_from_lark(tmp_path):
    run(GOOD, tmp_path)
    bad = run("float x = ;", tmp_path)
    assert not bad["ok"] and bad["lark"]
    assert any("unexpected ';'" in m for m in bad["messages"]), bad


def test_cached_table_is_lark_table():
    from fxc.syntax import parser

    fresh = parser._Tables.data_from_lark(parser._lark())
    cached = parser._table_data()
    for key in ("actions", "rules", "start", "end", "lex"):
        assert marshal.loads(marshal.dumps(fresh[key])) == cached[key], key
