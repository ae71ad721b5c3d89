"""fxc's GLSL against the glslang chain's GLSL on the GPU: every pass of every demo technique,
drawn by the same runtime, timed with timer queries.

Two steps, because spirv-cross is not on the GPU machine:

    python bench/gpu_compare.py --prepare [--chain-dir bench/chain_glsl]     # here: makes the data
    python bench/gpu_compare.py [--chain-dir bench/chain_glsl] [--size 1920x1080] [--frames 60]
                                [--json FILE] [effects...]                   # there: measures

**--prepare** runs the chain of bench/glslang_chain.py on every pass — the effect as plain HLSL
(fxc/syntax/plain.py), `glslangValidator -D --hlsl-dx9-compatible -V ...` to SPIR-V,
`spirv-cross --version 330 --no-es` to GLSL 330 — in two variants:

- `chain_spec`, **the same shaders**: a pass's `compile ps_3_0 PS(2, false)` compiles PS with
  those arguments, as Direct3D's effect compiler (and fxc) compile it: the plain HLSL gets a copy
  of the entry point whose literal `uniform` arguments are local constants (`const int numLayers
  = 2;`); arguments naming a parameter (a sampler) stay `uniform` parameters.  The ratio target
  is judged against this variant;
- `chain`, **the plain HLSL as bench/glslang_chain.py compiles it**: the entry points' `uniform`
  parameters stay uniforms (glslang puts them in `$Global`), so the chain's code branches and
  loops on values fxc folds.  What a user feeding glslang the effect's code without the
  compile arguments gets; reported beside, not judged.

It writes the GLSL with a manifest.json of what the runtime needs to drive it (from
`spirv-cross --reflect` and `spirv-dis`: the `$Global` block's members and offsets, the textures,
the semantics of the interface variables, the arguments bound to the remaining `uniform`
parameters).  To make the chain draw the picture fxc draws, and its two stages link as one GL
program, spirv-cross also gets:

- `--flip-vert-y --fixup-clipspace` for vertex shaders: Direct3D's clip space to GL's, as fxc's
  vertex shaders do (y flipped, z from [0, w] to [-w, w]); glslang keeps Vulkan's clip space;
- `--rename-interface-variable` for every vertex input (`fxc_a_<SEMANTIC>`) and every varying
  (`fxc_v_<SEMANTIC>`): GLSL 330 links varyings by name, and spirv-cross names them after the
  HLSL variables (`_entryPointOutput_UV` in one stage, `IN_UV` in the other), so the chain's
  GLSL as it comes does not link; the renaming changes no code;
- the `_Global` uniform block of each stage renamed (`_Global_vert`, `_Global_frag`): glslang
  gives each stage its own `$Global` with different members, and one GL program cannot hold two
  blocks of one name.  A textual rename of the block's name, nothing else.

**Measuring** renders each technique with fxc's programs and with each chain variant's in the
SAME EffectRunner (same Script, states, targets, textures, parameter values): a subclass here
swaps `runner.main.programs[(technique, pass)]` and, for the chain's programs, fills their std140
`_Global` blocks from the parameters' values (numpy, fxc.conformance.gl.std140_block), binds
their samplers to the units of the reflection's samplers and their vertex inputs by semantic.
fxc/runtime is not changed.  Per technique:

- images: a frame of each variant at the same time, compared with fxc's (mean and max absolute
  difference in 1/255); fxc's own frame drawn again gives the noise floor (an effect with
  feedback differs from itself);
- GPU time per pass: timer queries around each draw (the runner's `profile=True`), the variants
  interleaved frame by frame (each first in turn) to cancel drift, medians over the frames;
- frames per second and the runtime's CPU overhead per draw: frames without timer queries (a query
  read after every draw stalls the pipeline), frame time = issuing the frame + glFinish.

The ratio is fxc / chain GPU time over the passes both compiled (target: ≤ 1.05).  A pass the
chain cannot compile, link or draw is listed with the reason and left out of the ratio (fxc's
program draws it in both variants); a technique whose images disagree (mean difference above
2/255) is left out too.  On Mesa's llvmpipe "GPU" time is CPU rasterisation time on shared
cores: run it there to test the script, not for the numbers.  The chain's programs are fed by
this script's Python block upload, not a runtime's: compare CPU numbers of fxc only.
Benchmarks print numbers; they never fail on timing.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np  # noqa: E402

from fxc.effect import Ref  # noqa: E402
from fxc.runtime.runner import EffectRunner  # noqa: E402

MANIFEST_SCHEMA = 2
STAGE_OF = {"vert": "vs", "frag": "ps"}
BLOCK_BINDING = {"frag": 0, "vert": 1}   # glslang's bindings with --shift-cbuffer-binding 1 for vert
CROSS_FLAGS = ["--version", "330", "--no-es"]
VERT_FLAGS = ["--flip-vert-y", "--fixup-clipspace"]
TARGET_RATIO = 1.05                      # issue 9: fxc's GLSL at most 5% slower than the chain's
IMAGE_LIMIT = 2.0                        # mean absolute difference (1/255) above which two images disagree
VARIANTS = {
    "chain_spec": "the same shaders: literal compile arguments made constants of a copy of the entry point",
    "chain": "the plain HLSL as bench/glslang_chain.py compiles it: the entry points' uniform parameters stay "
             "uniforms",
}
JUDGED = "chain_spec"                    # the variant the ratio target is judged against


def _semantic(s: str) -> str:
    s = s.upper()
    return s if s[-1:].isdigit() else s + "0"


def _arg_json(v):
    if isinstance(v, Ref):
        return {"ref": v.name}
    if isinstance(v, bool):
        return int(v)
    if isinstance(v, tuple):
        return [_arg_json(x) for x in v]
    return v


# ============================================================================ --prepare (needs the tools)


def _interface(dis: str) -> list[dict]:
    """Input/Output variables with a Location: name, storage, location, semantic (spirv-dis)."""
    storage = dict((m.group(1), m.group(2)) for m in
                   re.finditer(r"^\s*%(\w+) = OpVariable %\w+ (Input|Output)\b", dis, re.M))
    locs = {m.group(1): int(m.group(2)) for m in re.finditer(r"OpDecorate %(\w+) Location (\d+)", dis)}
    sems = {m.group(1): m.group(2) for m in re.finditer(r'OpDecorateString %(\w+) UserSemantic "(\w+)"', dis)}
    return [{"id": v, "storage": s, "location": locs[v], "semantic": _semantic(sems.get(v, f"LOC{locs[v]}"))}
            for v, s in storage.items() if v in locs]


def _entry_function(r, binding):
    """The entry point's definition in the syntax tree for a compile binding: the overload whose
    `uniform` parameters take the binding's arguments."""
    from fxc.syntax import ast as A

    return next((d for d in r.unit.decls if isinstance(d, A.Function) and d.name == binding.entry and
                 d.body is not None and sum("uniform" in q.modifiers for q in d.params) == len(binding.args)), None)


def _literal(value, type_ref):
    from fxc.syntax import ast as A

    if isinstance(value, bool):
        return A.BoolLit(value)
    if isinstance(value, int):
        return A.IntLit(value, str(value))
    if isinstance(value, float):
        return A.FloatLit(value, repr(value))
    if isinstance(value, tuple):
        return A.Constructor(type_ref, tuple(_literal(x, type_ref) for x in value))
    raise ValueError(f"a compile argument this benchmark cannot write as HLSL: {value!r}")


def _specialised(fn, binding, name: str):
    """A copy of the entry point with the literal `uniform` arguments as local constants; returns
    it and the arguments left (name -> Ref), which stay `uniform` parameters."""
    from fxc.syntax import ast as A

    uniforms = [q for q in fn.params if "uniform" in q.modifiers]
    args = dict(zip([q.name for q in uniforms], binding.args))
    params, consts, left = [], [], {}
    for q in fn.params:
        if q.name in args and not isinstance(args[q.name], Ref):
            decl = A.VarDecl(("const",), q.type, (A.Declarator(q.name, q.dims, init=_literal(args[q.name], q.type)),))
            consts.append(A.DeclStmt(decl))
        else:
            params.append(q)
            if q.name in args:
                left[q.name] = _arg_json(args[q.name])
    body = replace(fn.body, stmts=(*consts, *fn.body.stmts))
    return replace(fn, name=name, params=tuple(params), body=body), left


def _pass_sources(r, p, variant: str):
    """The plain HLSL of one pass and the entry points glslang compiles: (text, {stage: entry},
    {stage: arguments bound to the entry's remaining uniform parameters})."""
    from fxc.syntax import ast as A
    from fxc.syntax.plain import plain_hlsl

    entries, args, clones = {}, {}, {}
    for stage, st in STAGE_OF.items():
        b = p.shader(st)
        if b is None:
            continue
        fn = _entry_function(r, b)
        entries[stage], args[stage] = b.entry, {}
        if fn is None:
            continue
        uniforms = [q.name for q in fn.params if "uniform" in q.modifiers]
        args[stage] = {n: _arg_json(a) for n, a in zip(uniforms, b.args)}
        if variant == "chain_spec" and any(not isinstance(a, Ref) for a in b.args):
            clone, args[stage] = _specialised(fn, b, f"{b.entry}_fxc_{stage}")
            clones[id(fn)] = [*clones.get(id(fn), []), clone]
            entries[stage] = clone.name
    decls = []
    for d in r.unit.decls:
        decls.append(d)
        if isinstance(d, A.Function):
            decls += clones.get(id(d), [])
    unit = A.TranslationUnit(tuple(decls))
    return plain_hlsl(unit, {entries["vert"]} if "vert" in entries else set()), entries, args


def _compile_stage(stage: str, entry: str, src: Path, include: Path, work: Path, tools) -> dict:
    """glslang, spirv-dis, spirv-cross (reflection and GLSL) for one stage; raises ChainError."""
    from glslang_chain import GLSLANG_FLAGS

    glslang, cross, dis = tools
    spv = work / f"{src.stem}.{stage}.spv"
    shift = ["--shift-cbuffer-binding", "1"] if stage == "vert" else []
    res = glslang.run([*GLSLANG_FLAGS, *shift, f"-I{include}", "-e", entry, "-S", stage, str(src), "-o", str(spv)])
    if res.returncode != 0:
        msg = next((ln for ln in (res.stdout + res.stderr).splitlines() if "ERROR" in ln), res.stdout[:160])
        raise ChainError(f"glslang rejects {stage} {entry}: {msg.strip()}")
    iface = _interface(subprocess.run([dis, str(spv)], capture_output=True, text=True).stdout)
    renames = []
    for v in iface:
        if stage == "vert" and v["storage"] == "Input":
            v["glsl"] = f"fxc_a_{v['semantic']}"
        elif (stage == "vert") == (v["storage"] == "Output"):
            v["glsl"] = f"fxc_v_{v['semantic']}"
        else:  # the pixel shader's colour outputs keep their names and locations
            continue
        renames += ["--rename-interface-variable", "in" if v["storage"] == "Input" else "out",
                    str(v["location"]), v["glsl"]]
    refl = subprocess.run([cross.path, str(spv), "--reflect", "--output", "/dev/stdout"],
                          capture_output=True, text=True, env=cross.env)
    out = work / f"{src.stem}.{stage}.glsl"
    res = cross.run([*CROSS_FLAGS, *(VERT_FLAGS if stage == "vert" else []), *renames, str(spv), "--output", str(out)])
    if res.returncode != 0 or refl.returncode != 0:
        raise ChainError(f"spirv-cross fails on {stage} {entry}: {(res.stderr or refl.stderr).strip()[:160]}")
    reflection = json.loads(refl.stdout)
    glsl = out.read_text()
    block = None
    ubos = reflection.get("ubos", [])
    if len(ubos) > 1:
        raise ChainError(f"{stage} {entry}: more than one uniform block")
    for ubo in ubos:
        gl_name = re.sub(r"\W", "_", ubo["name"])
        new_name = f"{gl_name}_{stage}"
        glsl, n = re.subn(rf"(\buniform\s+){re.escape(gl_name)}\b", rf"\g<1>{new_name}", glsl)
        if n != 1:
            raise ChainError(f"{stage} {entry}: block '{gl_name}' not found once in spirv-cross's GLSL")
        block = {"name": new_name, "size": ubo["block_size"], "members": reflection["types"][ubo["type"]]["members"]}
    if reflection.get("separate_images") or reflection.get("separate_samplers"):
        raise ChainError(f"{stage} {entry}: separate textures and samplers (not handled here)")
    bad = [v for v in iface if stage == "frag" and v["storage"] == "Output" and
           not re.fullmatch(rf"(?:COLOR|SV_TARGET){v['location']}", v["semantic"])]
    if bad:
        raise ChainError(f"frag {entry}: output {bad[0]['semantic']} at location {bad[0]['location']}")
    textures = [{"name": t["name"], "type": t["type"]} for t in reflection.get("textures", [])]
    lost = [t["name"] for t in textures if not re.search(rf"\buniform\s+\w+\s+{re.escape(t['name'])}\s*;", glsl)]
    if lost:
        raise ChainError(f"{stage} {entry}: spirv-cross renamed the sampler '{lost[0]}'")
    return {"glsl": glsl, "entry": entry, "block": block, "textures": textures,
            "inputs": [{"glsl": v["glsl"], "semantic": v["semantic"]} for v in iface
                       if stage == "vert" and v["storage"] == "Input"]}


def _effect_sources(path: Path):
    """Every pass's plain HLSL per variant, without the tools: what --prepare compiles, and
    what the measuring step hashes to notice an effect changed since."""
    from fxc.pipeline import compile_file

    r = compile_file(str(path), "glsl330")
    if not r.ok:
        raise RuntimeError(f"fxc does not compile {path}")
    out = []
    for t in r.effect.techniques:
        for p in t.passes:
            if p.shader("vs") is None or p.shader("ps") is None:
                continue
            for variant in VARIANTS:
                out.append((t.name, p.name, variant, *_pass_sources(r, p, variant)))
    return out


def _digest(sources) -> str:
    h = hashlib.sha256()
    for s in sources:
        h.update(f"{s[0]}.{s[1]}.{s[2]}\n{s[3]}".encode())
    return h.hexdigest()[:16]


def prepare_effect(path: Path, chain_dir: Path, tools, work: Path) -> dict:
    sources = _effect_sources(path)
    entry = {"digest": _digest(sources), "passes": {}}
    for k, (tech, pname, variant, text, entries, args) in enumerate(sources):
        item = entry["passes"].setdefault(f"{tech}.{pname}", {"technique": tech, "pass": pname})
        src = work / f"{variant}.{k}.hlsl"
        src.write_text(text)
        stages = {}
        try:
            for stage in ("vert", "frag"):
                stages[stage] = _compile_stage(stage, entries[stage], src, path.parent, work, tools)
        except ChainError as e:
            item[variant] = {"failure": str(e)}
            continue
        out = chain_dir / variant / path.stem
        out.mkdir(parents=True, exist_ok=True)
        for stage, s in stages.items():
            name = re.sub(r"[^\w.-]", "_", f"{tech}.{pname}.{stage}")
            (out / name).write_text(s.pop("glsl"))
            s["file"] = f"{variant}/{path.stem}/{name}"
            s["args"] = args.get(stage, {})
        item[variant] = {"stages": stages}
    return entry


def prepare(chain_dir: Path, effects: list[Path]) -> dict:
    from common import find_glslang, find_spirv_cross
    from fxc.backend.spirv import find_tool
    from glslang_chain import GLSLANG_FLAGS

    glslang, why_g = find_glslang()
    cross, why_c = find_spirv_cross()
    if glslang is None or cross is None:
        raise SystemExit(f"--prepare needs glslangValidator and spirv-cross: {why_g or why_c}")
    tools = (glslang, cross, find_tool("spirv-dis"))
    chain_dir.mkdir(parents=True, exist_ok=True)
    manifest = {"schema": MANIFEST_SCHEMA, "made": time.strftime("%Y-%m-%d %H:%M"),
                "tools": [glslang.note, cross.note],
                "glslang": " ".join(GLSLANG_FLAGS) + " [--shift-cbuffer-binding 1 for vert] -I<dir> -e ENTRY "
                           "-S vert|frag",
                "spirv_cross": " ".join(CROSS_FLAGS) + " [" + " ".join(VERT_FLAGS) + " for vert]"
                               " --rename-interface-variable ... (vertex inputs and varyings by semantic)",
                "variants": VARIANTS, "effects": {}}
    with tempfile.TemporaryDirectory() as tmp:
        for path in effects:
            work = Path(tmp) / path.stem
            work.mkdir()
            manifest["effects"][path.stem] = e = prepare_effect(path, chain_dir, tools, work)
            fails = {v: sum(1 for p in e["passes"].values() if "failure" in p.get(v, {})) for v in VARIANTS}
            print(f"{path.stem:28} {len(e['passes'])} passes; the chain cannot make: "
                  + ", ".join(f"{n} ({v})" for v, n in fails.items()), file=sys.stderr)
    (chain_dir / "manifest.json").write_text(json.dumps(manifest, indent=1))
    return manifest


# ============================================================================ the chain inside EffectRunner

_TYPE = re.compile(r"(?:(b|i|u|d)?vec(\d)|(mat)(\d)(?:x(\d))?|(float|int|uint|bool|double))\Z")


def _member_layout(m: dict) -> dict:
    """A reflection member as fxc.conformance.gl.std140_block wants it (HLSL rows and columns)."""
    t = _TYPE.match(m["type"])
    if t is None:
        raise ValueError(f"uniform '{m['name']}' has a type this benchmark does not fill: {m['type']}")
    out = {"offset": m["offset"], "dtype": "f4", "rows": 1, "cols": 1}
    if t.group(2):
        out["cols"] = int(t.group(2))
        out["dtype"] = {"i": "i4", "u": "u4", "b": "u4"}.get(t.group(1), "f4")
    elif t.group(3):  # GLSL matCxR of glslang: C columns = HLSL rows, R rows = HLSL columns
        c = int(t.group(4))
        r = int(t.group(5) or c)
        out.update(rows=c, cols=r, matrix=True, matrix_stride=m.get("matrix_stride", 16),
                   columns_are_rows=not m.get("row_major", False))
    else:
        out["dtype"] = {"int": "i4", "uint": "u4", "bool": "u4"}.get(t.group(6), "f4")
    if m.get("array"):
        out["array_size"] = int(m["array"][0])
        out["array_stride"] = m["array_stride"]
    return out


class ChainError(Exception):
    pass


class ChainProgram:
    """One pass of the chain: the linked program and how to feed it."""

    def __init__(self, runner: "ChainRunner", key, item: dict, chain_dir: Path):
        self.key = key
        st = item.get("stages", {})
        if set(st) != {"vert", "frag"}:
            raise ChainError(item.get("failure") or "the chain made no program for this pass")
        src = {s: (chain_dir / st[s]["file"]).read_text() for s in st}
        try:
            self.prog = runner.ctx.program(vertex_shader=src["vert"], fragment_shader=src["frag"])
        except Exception as e:  # moderngl: the driver's log as a plain Exception
            raise ChainError("the GL driver does not link the chain's GLSL: " +
                             " ".join(str(e).split())[:300]) from None
        self.blocks = []
        self.written: dict[int, bytes] = {}   # each block's bytes as last written
        try:
            self._bind(runner, st, runner.main.passes[key])
        except Exception:
            self.release()
            raise

    def _bind(self, runner: "ChainRunner", st: dict, info: dict) -> None:
        self.inputs = [(i["glsl"], i["semantic"]) for i in st["vert"]["inputs"]]
        # the uniform blocks: (binding, size, members with layout and where their value comes from, buffer)
        for stage in ("vert", "frag"):
            b = st[stage]["block"]
            if b is None or b["name"] not in self.prog:
                continue
            members = []
            for m in b["members"]:
                lay = _member_layout(m)
                lay["source"] = st[stage]["args"].get(m["name"], {"ref": m["name"]})
                members.append(lay)
            self.prog[b["name"]].binding = BLOCK_BINDING[stage]
            buf = runner.ctx.buffer(reserve=max(16, -(-b["size"] // 16) * 16))
            self.blocks.append((BLOCK_BINDING[stage], b["size"], members, buf))
        # samplers: the chain names them after the HLSL sampler (or the entry's uniform parameter)
        units = {}
        for k, s in enumerate(info["samplers"]):
            units.setdefault(s["sampler"], k)
            units.setdefault(s["glsl"], k)
        self.samplers = []
        for stage in ("vert", "frag"):
            for t in st[stage]["textures"]:
                arg = st[stage]["args"].get(t["name"])
                sampler = arg["ref"] if isinstance(arg, dict) else t["name"]
                if sampler not in units:
                    raise ChainError(f"sampler '{t['name']}' ({sampler}) is not among the reflection's samplers")
                if t["name"] in self.prog:
                    self.samplers.append((t["name"], units[sampler]))

    def upload(self, runner: "ChainRunner") -> None:
        from fxc.conformance.gl import std140_block

        effect = runner.active.effect
        for binding, size, members, buf in self.blocks:
            filled = []
            for m in members:
                src = m["source"]
                if isinstance(src, dict):
                    param = effect.parameter(src["ref"])
                    value = runner.value_of(src["ref"], param.semantic if param else None)
                else:
                    value = src
                try:
                    flat = np.asarray(value, "f8").reshape(-1)
                except (TypeError, ValueError):
                    continue  # strings, None: the member stays 0
                n = m["rows"] * m["cols"] * (m.get("array_size") or 1)
                if flat.size < n:
                    flat = np.concatenate([flat, np.zeros(n - flat.size)])
                filled.append({**m, "value": flat[:n]})
            data = std140_block(filled, size)[: buf.size]
            if self.written.get(binding) != data:  # a block rewritten at every draw costs the GPU a copy
                buf.write(data)
                self.written[binding] = data
            buf.bind_to_uniform_block(binding)
        for name, unit in self.samplers:
            self.prog[name].value = unit

    def vertex_array(self, runner, mesh):
        content = []
        for name, sem in self.inputs:
            if name not in self.prog:
                continue
            data = mesh.streams.get(sem)
            if data is None:
                runner.warn(f"the mesh '{mesh.name}' has no {sem} stream: the chain's '{name}' reads (0, 0, 0, 1)")
                continue
            buf = runner.ctx.buffer(np.ascontiguousarray(data, "f4").tobytes())
            content.append((buf, f"{data.shape[1]}f", name))
        index = runner.ctx.buffer(mesh.indices.astype("u4").tobytes()) if mesh.indices is not None else None
        vao = runner.ctx.vertex_array(self.prog, content, index_buffer=index, index_element_size=4)
        vao.extra = [b for b, _, _ in content] + ([index] if index is not None else [])
        return vao

    def release(self) -> None:
        for _, _, _, buf in self.blocks:
            buf.release()
        self.prog.release()


class ChainRunner(EffectRunner):
    """An EffectRunner that draws each pass with fxc's program or with a chain variant's."""

    def __init__(self, path: str, chain: dict, chain_dir: Path, variants: list[str], **kw):
        super().__init__(path, **kw)
        self.fxc_programs = dict(self.main.programs)
        self.chain_programs: dict[str, dict[tuple[str, str], ChainProgram]] = {v: {} for v in variants}
        self.chain_failures: dict[str, dict[tuple[str, str], str]] = {v: {} for v in variants}
        for v in variants:
            for key in self.fxc_programs:
                item = chain["passes"].get(f"{key[0]}.{key[1]}", {}).get(v)
                if item is None:
                    self.chain_failures[v][key] = "not in the chain's manifest (run --prepare again)"
                    continue
                try:
                    self.chain_programs[v][key] = ChainProgram(self, key, item, chain_dir)
                except ChainError as e:
                    self.chain_failures[v][key] = str(e)
                except (OSError, ValueError, KeyError) as e:  # a missing file, a member type not handled here
                    self.chain_failures[v][key] = f"{type(e).__name__}: {e}"
        self._by_prog = {id(c.prog): c for progs in self.chain_programs.values() for c in progs.values()}
        self.variant = "fxc"

    def use(self, variant: str) -> None:
        self.variant = variant
        chain = self.chain_programs.get(variant, {})
        for key, prog in self.fxc_programs.items():
            c = chain.get(key)
            self.main.programs[key] = c.prog if c is not None else prog

    def _upload(self, prog, info) -> None:
        c = self._by_prog.get(id(prog))
        if c is None:
            super()._upload(prog, info)
        else:
            c.upload(self)

    def _draw_mesh(self, compiled, prog, mesh, info) -> None:
        import moderngl

        c = self._by_prog.get(id(prog))
        if c is None:
            return super()._draw_mesh(compiled, prog, mesh, info)
        key = (id(prog), mesh.name)
        vao = compiled.vaos.get(key)
        if vao is None:
            vao = compiled.vaos[key] = c.vertex_array(self, mesh)
        vao.render(moderngl.TRIANGLE_STRIP if mesh.primitive == "triangle_strip" else moderngl.TRIANGLES)

    def release(self) -> None:
        self.use("fxc")
        super().release()
        for progs in self.chain_programs.values():
            for c in progs.values():
                c.release()
            progs.clear()


# ============================================================================ measuring


def _image_diff(a: np.ndarray, b: np.ndarray) -> dict:
    d = np.abs(a.astype("i4") - b.astype("i4"))[..., :3]
    return {"mean": float(d.mean()), "max": int(d.max()), "over_2": float((d.max(axis=-1) > 2).mean())}


def _orders(names: list[str], frames: int):
    """Each frame's order of the variants: each first in turn, and reversed every other round
    (ABBA for two), so no variant always follows the same one."""
    n = len(names)
    for k in range(frames):
        order = names[k % n:] + names[:k % n]
        yield k, (order if (k // n) % 2 == 0 else order[::-1])


def _technique(runner: ChainRunner, ctx, tech, variants: list[str], frames: int) -> dict:
    name = tech.name
    params = {"UsePhoto": False} if runner.effect.parameter("UsePhoto") else None
    names = ["fxc", *variants]
    images = {}
    for v in [*names, "fxc again"]:
        runner.use(v.split()[0])
        images[v] = runner.render(name, params, time=0.5).image
    for v in names:  # warm: programs, vertex arrays, targets, textures
        runner.use(v)
        for _ in range(2):
            runner.render(name, params, read=False)
    gpu = {v: {} for v in names}
    draws = []
    for k, order in _orders(names, frames):
        for v in order:
            runner.use(v)
            runner.pass_times.clear()
            runner.render(name, params, time=k / 60, read=False)
            # by pass name: the runner files a draw under the first technique holding an equal Pass
            # (techniques that share passes, as bloom's two do)
            for key, ns in runner.pass_times.items():
                gpu[v].setdefault(key[1], []).append(sum(ns) / 1e6)
            if v == "fxc":
                draws.append(sum(len(ns) for ns in runner.pass_times.values()))
    frame = {v: [] for v in names}
    runner.profile = False
    try:
        for k, order in _orders(names, frames):
            for v in order:
                runner.use(v)
                ctx.finish()
                t0 = time.perf_counter()
                runner.render(name, params, time=k / 60, read=False)
                ctx.finish()
                frame[v].append((time.perf_counter() - t0) * 1e3)
    finally:
        runner.profile = True
    passes = [p.name for p in tech.passes]
    med = {v: {p: statistics.median(gpu[v][p]) if gpu[v].get(p) else None for p in passes} for v in names}
    fxc_all = sum(x for x in med["fxc"].values() if x is not None)
    n_draws = max(1, statistics.median(draws) if draws else 1)
    frame_ms = {v: statistics.median(frame[v]) for v in names}
    row = {"passes": passes, "drawn_passes": sum(1 for x in med["fxc"].values() if x is not None),
           "per_pass": [{"pass": p, **{f"{v}_ms": med[v][p] for v in names}} for p in passes],
           "fxc_gpu_ms_all_passes": fxc_all, "draws_per_frame": n_draws,
           "fxc_frame_ms": frame_ms["fxc"], "fxc_fps": 1000 / frame_ms["fxc"],
           "fxc_cpu_overhead_ms_per_draw": max(0.0, frame_ms["fxc"] - fxc_all) / n_draws,
           "image_fxc_self": _image_diff(images["fxc"], images["fxc again"]), "variants": {}}
    for v in variants:
        failures = {k[1]: why for k, why in runner.chain_failures[v].items() if k[0] == name}
        both = [p for p in passes if med["fxc"][p] is not None and med[v][p] and p not in failures]
        f = sum(med["fxc"][p] for p in both)
        c = sum(med[v][p] for p in both)
        image = _image_diff(images["fxc"], images[v])
        row["variants"][v] = {"failures": failures, "compared_passes": len(both), "fxc_gpu_ms": f, "gpu_ms": c,
                              "ratio": f / c if c > 0 else None, "image": image,
                              "image_agrees": image["mean"] <= IMAGE_LIMIT,
                              "frame_ms": frame_ms[v], "fps": 1000 / frame_ms[v]}
        for item in row["per_pass"]:
            if item["pass"] in both:
                item[f"{v}_ratio"] = med["fxc"][item["pass"]] / med[v][item["pass"]]
    return row


def measure_effect(path: Path, chain: dict, chain_dir: Path, variants: list[str], size, frames: int, ctx) -> list:
    rows = []
    runner = ChainRunner(str(path), chain, chain_dir, variants, size=size, ctx=ctx, profile=True)
    try:
        for tech in runner.effect.techniques:
            row = {"effect": path.stem, "technique": tech.name}
            try:
                row.update(_technique(runner, ctx, tech, variants, frames))
            except Exception as e:  # noqa: BLE001 — a benchmark reports and goes on
                row["error"] = f"{type(e).__name__}: {' '.join(str(e).split())[:300]}"
                runner.use("fxc")
            rows.append(row)
    finally:
        runner.release()
    return rows


def summary(rows: list[dict], variant: str) -> dict:
    vs = [(r, r["variants"][variant]) for r in rows if variant in r.get("variants", {})]
    ok = [(r, v) for r, v in vs if v["ratio"] is not None and v["image_agrees"]]
    fxc = sum(v["fxc_gpu_ms"] for _, v in ok)
    chain = sum(v["gpu_ms"] for _, v in ok)
    ratios = [v["ratio"] for _, v in ok]
    worst = max(ok, key=lambda rv: rv[1]["ratio"], default=None)
    return {"techniques": len(rows), "compared": len(ok),
            "fxc_gpu_ms": fxc, "chain_gpu_ms": chain,
            "total_ratio": fxc / chain if chain else None,
            "geomean_ratio": float(np.exp(np.mean(np.log(ratios)))) if ratios else None,
            "within_target": sum(1 for x in ratios if x <= TARGET_RATIO),
            "worst": {"effect": worst[0]["effect"], "technique": worst[0]["technique"], "ratio": worst[1]["ratio"]}
            if worst else None,
            "chain_failures": sum(len(v["failures"]) for _, v in vs),
            "errors": sum(1 for r in rows if "error" in r),
            "images_disagree": [f"{r['effect']}/{r['technique']}" for r, v in vs if not v["image_agrees"]],
            "image_mean_max": max((v["image"]["mean"] for _, v in vs), default=None)}


# ============================================================================ bench/RESULTS.md


def _fmt(x, digits=3) -> str:
    return "–" if x is None else f"{x:.{digits}f}"


def _gpu_fps(r: dict, v: str) -> str:
    """1000 / GPU ms per frame: the frame rate were the runtime's CPU time free.  Passes a
    variant does not draw are fxc's in both."""
    x = r["variants"][v]
    rest = r["fxc_gpu_ms_all_passes"] - x["fxc_gpu_ms"]
    c = x["gpu_ms"] + rest
    return f"{1000 / c:.0f}" if c > 0 else "–"


def target_row(data: dict | None) -> list[str]:
    """The ratio target's row of RESULTS.md's table of targets."""
    name = f"generated GLSL no slower on the GPU than the glslang chain's (ratio ≤ {TARGET_RATIO})"
    if data is None:
        return [name, "needs the GPU run (`bench/gpu_compare.py`, timer queries at 1920×1080)", "pending GPU run"]
    where = f"{data['renderer']} at {data['size'][0]}×{data['size'][1]}"
    if data["llvmpipe"]:
        return [name, f"measured on {where} only: llvmpipe's timer queries say nothing about a GPU",
                "pending GPU run"]
    judged = data["judged"]
    s = data["summary"][judged]
    if s["total_ratio"] is None:
        return [name, f"no technique compared on {where}", "**not measured**"]
    w = s["worst"]
    status = ("**met**" if s["within_target"] == s["compared"] else
              "**met in total, not per technique**" if s["total_ratio"] <= TARGET_RATIO else "**not met**")
    text = (f"GPU time fxc / chain {s['total_ratio']:.3f} over {s['compared']} techniques (geometric mean "
            f"{s['geomean_ratio']:.3f}), the chain given the same shaders (compile arguments as constants); "
            f"{s['within_target']} of {s['compared']} within {TARGET_RATIO}; worst {w['effect']}/{w['technique']} "
            f"{w['ratio']:.3f}")
    other = data["summary"].get("chain")
    if judged != "chain" and other and other["total_ratio"] is not None:
        text += f"; against the plain HLSL (arguments as uniforms) {other['total_ratio']:.3f}"
    if data.get("fxc_glsl") != fxc_glsl_digest():
        status = (f"{status} at fxc {data['fxc'].split()[0]}, whose GLSL differs from today's: "
                  "**to be measured again**")
    return [name, f"{text}; {where}", status]


def markdown(data: dict | None, render: dict | None = None) -> str:
    """RESULTS.md's GPU section from this script's JSON and bench/render.py's."""
    from common import table

    out = []
    if data is None:
        out.append("Not measured in this run: `python bench/run_all.py --gpu-json FILE` takes the JSON of "
                   "`bench/gpu_compare.py --json FILE` from a GPU machine.\n")
    else:
        variants = data["variants"]
        out.append(f"{data['renderer']} ({data.get('version') or 'GL'}), {data['size'][0]}×{data['size'][1]}, "
                   f"medians of {data['frames']} frames per variant; measured {data.get('made', '?')} with fxc "
                   f"{data.get('fxc', '?')}; the chain's GLSL made {data['chain']['made']} by "
                   f"{'; '.join(data['chain']['tools'])}.")
        if data["llvmpipe"]:
            out.append("\n**llvmpipe**: these \"GPU\" times are CPU rasterisation on shared cores and say nothing "
                       "about a GPU; the section is a test of the script.")
        out.append("")
        out.append(
            "Each technique is drawn by the same EffectRunner with fxc's programs and with the glslang chain's "
            "(made beforehand by `bench/gpu_compare.py --prepare`: `glslangValidator " + data["chain"]["glslang"]
            + "`, then `spirv-cross " + data["chain"]["spirv_cross"] + "`), with the same Script, states, "
            "targets, textures and parameter values, the variants interleaved frame by frame.  Two chain "
            "variants: **spec**, the same shaders — the pass's literal compile arguments "
            "(`compile ps_3_0 PS(2, false)`) made constants of a copy of the entry point, as Direct3D's effect "
            "compiler and fxc compile them (the target is judged on this one); **plain**, the plain HLSL as "
            "`bench/glslang_chain.py` compiles it, the entry points' `uniform` parameters left as uniforms, "
            "so that code branches and loops on values fxc folds.  **GPU ms**: the sum over the technique's "
            "passes of each pass's median timer-query time, over the passes both compiled.  **Ratio**: "
            "fxc / chain (below 1: fxc's GLSL is faster).  **fxc fps**: frames with fxc's programs and no timer "
            "queries, issuing the frame plus glFinish; the Python runtime's CPU time bounds them, not the GPU "
            "(the chain's programs are fed by this script's Python block upload, not by a runtime, so their "
            "measured frame rate is only in the JSON).  **GPU-bound fps**: 1000 / GPU ms per frame, the frame "
            "rate were the CPU free.  **fxc CPU ms per draw**: fxc's frame time less its GPU time, per draw.  "
            "**Image Δ**: mean (and max) absolute difference from fxc's frame, RGB, in 1/255.")
        out.append("")
        short = {"chain_spec": "spec", "chain": "plain"}
        header = ["effect", "technique", "passes", "fxc GPU ms"]
        for v in variants:
            header += [f"{short.get(v, v)} GPU ms", f"ratio vs {short.get(v, v)}"]
        header += ["fxc fps", "GPU-bound fps fxc / " + " / ".join(short.get(v, v) for v in variants),
                   "fxc CPU ms per draw", "image Δ " + " / ".join(short.get(v, v) for v in variants)]
        rows = []
        for r in data["rows"]:
            if "error" in r:
                rows.append([r["effect"], r["technique"], "error"] + [""] * (len(header) - 3))
                continue
            row = [r["effect"], r["technique"], r["drawn_passes"], _fmt(r["fxc_gpu_ms_all_passes"])]
            for v in variants:
                x = r["variants"][v]
                row += [_fmt(x["gpu_ms"]) + ("" if x["compared_passes"] == r["drawn_passes"] else
                                             f" ({x['compared_passes']} passes)"), _fmt(x["ratio"])]
            fps = [f"{1000 / r['fxc_gpu_ms_all_passes']:.0f}" if r["fxc_gpu_ms_all_passes"] > 0 else "–"]
            row += [_fmt(r["fxc_fps"], 0), " / ".join(fps + [_gpu_fps(r, v) for v in variants]),
                    _fmt(r["fxc_cpu_overhead_ms_per_draw"]),
                    " / ".join(f"{r['variants'][v]['image']['mean']:.2f} ({r['variants'][v]['image']['max']})"
                               for v in variants)]
            rows.append(row)
        total = ["**all**", "", sum(r.get("drawn_passes", 0) for r in data["rows"]),
                 _fmt(sum(r.get("fxc_gpu_ms_all_passes", 0) for r in data["rows"]))]
        for v in variants:
            s = data["summary"][v]
            total += [_fmt(s["chain_gpu_ms"]), f"**{_fmt(s['total_ratio'])}**"]
        rows.append(total + [""] * (len(header) - len(total)))
        out.append(table(header, rows, "ll" + "r" * (len(header) - 2)))
        out.append("")
        for v in variants:
            s = data["summary"][v]
            if s["total_ratio"] is not None:
                out.append(f"- **{short.get(v, v)}** ({variants[v]}): fxc / chain = {s['total_ratio']:.3f} in total "
                           f"GPU time (fxc {s['fxc_gpu_ms']:.3f} ms, chain {s['chain_gpu_ms']:.3f} ms over the "
                           f"compared passes), geometric mean of the techniques' ratios {s['geomean_ratio']:.3f}; "
                           f"{s['within_target']} of {s['compared']} techniques within {TARGET_RATIO}; worst "
                           f"{s['worst']['effect']}/{s['worst']['technique']} {s['worst']['ratio']:.3f}.")
        for v in variants:
            fails = [f"- {short.get(v, v)}: {r['effect']}/{r['technique']}, pass {p}: {why}" for r in data["rows"]
                     if v in r.get("variants", {}) for p, why in r["variants"][v]["failures"].items()]
            if fails:
                out += ["", f"Passes the chain ({short.get(v, v)}) cannot draw (fxc's program draws them in both; "
                        "not in the ratio):", "", *fails]
            bad = data["summary"][v]["images_disagree"]
            if bad:
                out += ["", f"Images that differ from fxc's by more than {IMAGE_LIMIT}/255 on average "
                        f"({short.get(v, v)}; left out of the totals): " + ", ".join(bad) + "."]
        errors = [f"- {r['effect']}/{r['technique']}: {r['error']}" for r in data["rows"] if "error" in r]
        if errors:
            out += ["", "Techniques that failed to render:", "", *errors]
        if data.get("stale"):
            out += ["", "The chain's GLSL predates a change of: " + ", ".join(data["stale"]) +
                    " (run `--prepare` again)."]
        per_pass = []
        for r in data["rows"]:
            for p in r.get("per_pass", ()):
                if p["fxc_ms"] is None:
                    continue
                per_pass.append([r["effect"], r["technique"], p["pass"], _fmt(p["fxc_ms"], 4)] +
                                [x for v in variants for x in (_fmt(p.get(f"{v}_ms"), 4), _fmt(p.get(f"{v}_ratio")))])
        out += ["", "<details><summary>Per pass</summary>", "",
                table(["effect", "technique", "pass", "fxc GPU ms"] +
                      [x for v in variants for x in (f"{short.get(v, v)} GPU ms", f"ratio vs {short.get(v, v)}")],
                      per_pass, "lll" + "r" * (1 + 2 * len(variants))),
                "", "</details>", ""]
    if render is not None:
        out.append(f"### Every technique through the runtime (`bench/render.py`)\n\n{render['renderer']}, "
                   f"{render['size'][0]}×{render['size'][1]}: frame time with a timer query around every draw "
                   "(issuing the frame, the queries' waits and glFinish), GPU time summed over the passes, and "
                   "the runtime's CPU overhead per draw (frame time less GPU time, per draw).\n")
        rows = [[r["effect"], r["technique"], _fmt(r["frame_ms"], 2), _fmt(r["fps"], 0), _fmt(r["gpu_ms"]),
                 _fmt(r["cpu_overhead_ms_per_draw"])] for r in render["rows"]]
        out.append(table(["effect", "technique", "frame ms", "fps", "GPU ms", "CPU ms per draw"], rows, "llrrrr"))
        out.append("")
    return "\n".join(out) + "\n"


def print_table(data: dict) -> None:
    variants = list(data["variants"])
    print(f"# {data['renderer']} — {data['size'][0]}x{data['size'][1]}, medians of {data['frames']} frames per "
          f"variant, interleaved")
    if data["llvmpipe"]:
        print("# llvmpipe: 'GPU' times are CPU rasterisation on shared cores; the ratios mean nothing here")
    head = f"{'effect':24} {'technique':26} {'fxc gpu':>8}"
    for v in variants:
        head += f" {v:>10} {'ratio':>6} {'img Δ':>6}"
    print(head + f" {'fxc fps':>8} {'cpu/draw':>8} {'self Δ':>6}  notes")
    for r in data["rows"]:
        if "error" in r:
            print(f"{r['effect']:24} {r['technique']:26} error: {r['error']}")
            continue
        line = f"{r['effect']:24} {r['technique']:26} {r['fxc_gpu_ms_all_passes']:8.3f}"
        notes = []
        for v in variants:
            x = r["variants"][v]
            line += f" {x['gpu_ms']:10.3f} {_fmt(x['ratio']):>6} {x['image']['mean']:6.2f}"
            notes += [f"{v} {p}: {why}" for p, why in x["failures"].items()]
        print(line + f" {r['fxc_fps']:8.1f} {r['fxc_cpu_overhead_ms_per_draw']:8.3f} "
                     f"{r['image_fxc_self']['mean']:6.2f}  {'; '.join(notes)[:160]}")
    for v in variants:
        s = data["summary"][v]
        if s["total_ratio"] is not None:
            print(f"# {v}: fxc / chain GPU time {s['total_ratio']:.3f} in total, geometric mean "
                  f"{s['geomean_ratio']:.3f}; {s['within_target']} of {s['compared']} techniques within "
                  f"{TARGET_RATIO}; worst {s['worst']['effect']}/{s['worst']['technique']} {s['worst']['ratio']:.3f}")
        print(f"# {v}: {s['chain_failures']} passes the chain cannot draw; {s['errors']} techniques with errors")
        if s["images_disagree"]:
            print(f"# {v}: images differ from fxc's by more than {IMAGE_LIMIT}/255 on average (left out of the "
                  f"ratio): {', '.join(s['images_disagree'])}")


def run(chain_dir: Path, effects: list[Path], size, frames: int, backend: str = "egl") -> dict:
    from fxc.runtime.context import create_context

    manifest_path = chain_dir / "manifest.json"
    if not manifest_path.is_file():
        raise SystemExit(f"{manifest_path} is missing: run `python bench/gpu_compare.py --prepare --chain-dir "
                         f"{chain_dir}` on a machine with glslangValidator and spirv-cross first")
    manifest = json.loads(manifest_path.read_text())
    if manifest.get("schema") != MANIFEST_SCHEMA:
        raise SystemExit(f"{manifest_path} is of another version of this script: run --prepare again")
    variants = list(manifest["variants"])
    ctx = create_context(backend)
    renderer = ctx.info["GL_RENDERER"]
    data = {"made": time.strftime("%Y-%m-%d %H:%M"), "fxc": _git_head(), "renderer": renderer,
            "vendor": ctx.info.get("GL_VENDOR"), "version": ctx.info.get("GL_VERSION"),
            "llvmpipe": "llvmpipe" in renderer.lower(), "size": list(size), "frames": frames,
            "chain": {k: manifest[k] for k in ("made", "tools", "glslang", "spirv_cross")},
            "variants": manifest["variants"], "judged": JUDGED if JUDGED in variants else variants[0],
            "stale": [], "fxc_glsl": fxc_glsl_digest(effects), "rows": []}
    for path in effects:
        chain = manifest["effects"].get(path.stem)
        if chain is None:
            print(f"# {path.stem}: not in the manifest, skipped", file=sys.stderr)
            continue
        if _stale(path, chain):
            data["stale"].append(path.stem)
            print(f"# {path.stem}: the effect changed since --prepare; the chain's GLSL may be out of date",
                  file=sys.stderr)
        data["rows"] += measure_effect(path, chain, chain_dir, variants, size, frames, ctx)
    data["summary"] = {v: summary(data["rows"], v) for v in variants}
    return data


def fxc_glsl_digest(effects: list[Path] | None = None) -> str:
    """A digest of the glsl330 fxc emits for the demo effects: RESULTS.md compares the one recorded
    with a GPU run against today's, so a GPU ratio of shaders fxc no longer emits is not claimed."""
    from fxc.pipeline import compile_file

    h = hashlib.sha256()
    for path in sorted(effects or (ROOT / "effects").glob("*.fx")):
        for cp in compile_file(str(path), "glsl330").passes:
            for stage in sorted(cp.sources):
                h.update(f"{path.name}/{cp.technique}/{cp.name}/{stage}\n{cp.sources[stage]}".encode())
    return h.hexdigest()[:16]


def _git_head() -> str:
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True)
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                               capture_output=True, text=True)
    except OSError:
        return "unknown"
    h = head.stdout.strip()
    return (h + (" with uncommitted changes" if dirty.stdout.strip() else "")) if h else "unknown"


def _stale(path: Path, chain: dict) -> bool:
    try:
        return _digest(_effect_sources(path)) != chain["digest"]
    except Exception:  # noqa: BLE001
        return True


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--chain-dir", default=str(ROOT / "bench" / "chain_glsl"),
                    help="the chain's GLSL and manifest (made by --prepare; default bench/chain_glsl)")
    ap.add_argument("--prepare", action="store_true", help="make the chain's GLSL (needs glslangValidator, "
                    "spirv-cross, spirv-dis) and stop")
    ap.add_argument("--size", default="1920x1080")
    ap.add_argument("--frames", type=int, default=60, help="frames per variant and technique")
    ap.add_argument("--json", metavar="FILE", help="write the results here")
    ap.add_argument("--backend", default="egl")
    ap.add_argument("effects", nargs="*", help="effect files (default: effects/*.fx)")
    args = ap.parse_args(argv)
    paths = [Path(p) for p in args.effects] or sorted((ROOT / "effects").glob("*.fx"))
    chain_dir = Path(args.chain_dir)
    if args.prepare:
        prepare(chain_dir, paths)
        print(f"wrote {chain_dir}", file=sys.stderr)
        return 0
    size = tuple(int(x) for x in args.size.lower().split("x"))
    data = run(chain_dir, paths, size, args.frames, args.backend)
    print_table(data)
    if args.json:
        Path(args.json).write_text(json.dumps(data, indent=1))
        print(f"# wrote {args.json}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
