"""The compiler's stages, run in order on one effect file.

Each stage reads the previous stage's output and writes diagnostics; a stage that finds errors
ends the run after it, so later stages never see broken input.  This is the library API the CLI
and the tests call.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Mapping, Sequence

from .diagnostics import Diagnostics, FatalError
from .source import SourceFile, SourceManager
from .syntax import ast as A

if TYPE_CHECKING:  # the stages import these when they run
    from .effect import Effect
    from .semantic.ir import Module


@dataclass
class Options:
    defines: Mapping[str, str] = field(default_factory=dict)
    include_dirs: Sequence[str] = ()
    single_stage: bool = False  # plain-shader mode: a pass may have one shader only


@dataclass
class FrontEndResult:
    unit: A.TranslationUnit | None
    diags: Diagnostics
    sources: SourceManager
    file: SourceFile | None

    @property
    def ok(self) -> bool:
        return self.unit is not None and not self.diags.has_errors


def _front_end(file: SourceFile, sources: SourceManager, diags: Diagnostics,
               options: Options) -> A.TranslationUnit | None:
    from .preprocess import preprocess
    from .syntax.parser import parse_tokens

    try:
        toks = preprocess(file, sources, diags, defines=dict(options.defines),
                          include_dirs=list(options.include_dirs))
        if diags.has_errors:
            return None
        unit = parse_tokens(toks, diags)
        return None if diags.has_errors else unit
    except FatalError as e:
        diags.error("too-many-errors", str(e), None)
        return None


def parse_file(path: str, options: Options | None = None) -> FrontEndResult:
    """Preprocess and parse an effect file.  OSError propagates (the caller reports I/O)."""
    sources, diags = SourceManager(), Diagnostics()
    file = sources.load(path)
    unit = _front_end(file, sources, diags, options or Options())
    return FrontEndResult(unit, diags, sources, file)


def parse_source(text: str, name: str = "<input>", options: Options | None = None) -> FrontEndResult:
    """Preprocess and parse effect source held in memory; includes resolve from the cwd."""
    sources, diags = SourceManager(), Diagnostics()
    file = sources.add(name, text)
    unit = _front_end(file, sources, diags, options or Options())
    return FrontEndResult(unit, diags, sources, file)


@dataclass
class CheckResult(FrontEndResult):
    module: "Module | None" = None
    effect: "Effect | None" = None

    @property
    def ok(self) -> bool:
        return self.effect is not None and not self.diags.has_errors


def _check(front: FrontEndResult, options: Options | None = None) -> CheckResult:
    from .semantic.check import Checker
    from .semantic.techniques import EffectBuilder

    result = CheckResult(front.unit, front.diags, front.sources, front.file)
    if not front.ok:
        return result
    try:
        checker = Checker(front.unit, front.diags)
        module = checker.check()
        single = bool(options and options.single_stage)
        effect = EffectBuilder(checker, module, front.file.path, single_stage=single).build()
    except FatalError as e:
        front.diags.error("too-many-errors", str(e), None)
        return result
    result.module, result.effect = module, effect
    return result


def check_file(path: str, options: Options | None = None) -> CheckResult:
    """Preprocess, parse and check an effect file: the typed IR and the effect model."""
    return _check(parse_file(path, options), options)


def check_source(text: str, name: str = "<input>", options: Options | None = None) -> CheckResult:
    return _check(parse_source(text, name, options), options)


TARGETS = ("glsl330", "es300", "glsl450", "spirv")


@dataclass
class CompiledPass:
    technique: str
    name: str
    sources: dict[str, str]          # stage -> GLSL source
    spirv: dict[str, bytes]          # stage -> SPIR-V module (target spirv)
    programs: dict


@dataclass
class CompileResult(CheckResult):
    target: str = "glsl330"
    passes: list[CompiledPass] | None = None

    @property
    def ok(self) -> bool:
        return self.passes is not None and not self.diags.has_errors

    def reflection(self, files: dict[tuple, dict[str, str]] | None = None) -> dict:
        """The reflection document; files maps (technique, pass) to stage file names."""
        from .backend.reflect import effect_json

        files = files or {}
        by_name = {(t.name, p.name): (t, p) for t in self.effect.techniques for p in t.passes}
        passes = [(*by_name[(cp.technique, cp.name)], cp.programs, files.get((cp.technique, cp.name), {}))
                  for cp in self.passes]
        return effect_json(self.effect, self.target, passes)


def _compile(checked: CheckResult, target: str, technique: str | None = None,
             pass_name: str | None = None) -> CompileResult:
    from .backend.dialects import DIALECTS
    from .backend.glsl import emit_stage
    from .lower import lower_pass

    result = CompileResult(checked.unit, checked.diags, checked.sources, checked.file, checked.module,
                           checked.effect, target)
    if not checked.ok:
        return result
    dialect = DIALECTS["glsl450" if target == "spirv" else target]
    passes = []
    for t in checked.effect.techniques:
        if technique is not None and t.name != technique:
            continue
        for p in t.passes:
            if pass_name is not None and p.name != pass_name:
                continue
            programs = lower_pass(checked.module, checked.effect, t, p)
            sources = {}
            for stage, prog in programs.items():
                src = emit_stage(prog, dialect, checked.diags)
                if src is not None:
                    sources[stage] = src
            spirv = _to_spirv(sources, checked.diags, p) if target == "spirv" else {}
            passes.append(CompiledPass(t.name, p.name, sources, spirv, programs))
    if technique is not None and not any(t.name == technique for t in checked.effect.techniques):
        names = ", ".join(t.name for t in checked.effect.techniques)
        checked.diags.error("no-technique", f"the effect has no technique '{technique}' (it has: {names})", None)
    elif pass_name is not None and not passes:
        checked.diags.error("no-pass", f"no pass '{pass_name}' in the selected techniques", None)
    result.passes = passes
    return result


def _to_spirv(sources: dict[str, str], diags: Diagnostics, p) -> dict[str, bytes]:
    from .backend import spirv

    out = {}
    for stage, src in sources.items():
        try:
            module, messages = spirv.compile_glsl(src, stage)
        except spirv.ToolMissing as e:
            diags.error("tool-missing", str(e), None)
            return out
        if module is None:
            diags.error("internal", f"glslang rejected the generated {stage} shader of pass '{p.name}' "
                        f"(a bug in fxc): {messages.strip()}", p.span)
            continue
        out[stage] = module
    return out


def compile_file(path: str, target: str = "glsl330", options: Options | None = None,
                 technique: str | None = None, pass_name: str | None = None) -> CompileResult:
    """Check an effect and compile its passes (all, or the selected ones) for a target."""
    return _compile(check_file(path, options), target, technique, pass_name)


def compile_source(text: str, name: str = "<input>", target: str = "glsl330",
                   options: Options | None = None) -> CompileResult:
    return _compile(check_source(text, name, options), target)
