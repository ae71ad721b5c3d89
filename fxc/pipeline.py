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


def _check(front: FrontEndResult) -> CheckResult:
    from .semantic.check import Checker
    from .semantic.techniques import EffectBuilder

    result = CheckResult(front.unit, front.diags, front.sources, front.file)
    if not front.ok:
        return result
    try:
        checker = Checker(front.unit, front.diags)
        module = checker.check()
        effect = EffectBuilder(checker, module, front.file.path).build()
    except FatalError as e:
        front.diags.error("too-many-errors", str(e), None)
        return result
    result.module, result.effect = module, effect
    return result


def check_file(path: str, options: Options | None = None) -> CheckResult:
    """Preprocess, parse and check an effect file: the typed IR and the effect model."""
    return _check(parse_file(path, options))


def check_source(text: str, name: str = "<input>", options: Options | None = None) -> CheckResult:
    return _check(parse_source(text, name, options))
