"""The DXSAS `Script` annotation parser.

FX Composer drives render targets, clears, draws and loops from `string Script = "...";`
annotations on the STANDARDSGLOBAL parameter, on techniques and on passes (shared/reference/
DXSAS.md §4).  This module turns one such string into `ScriptCommand`s, once, at compile time, so
that every mistake is a located diagnostic and the runtime's interpreter only ever sees
well-formed commands.  The command table below is the only place that knows the language.

Lexical rules (DXSAS.md §4.1): commands are separated by `;` (a trailing `;` is optional, empty
commands are skipped), each is `Name=Value`, `Name=` or a bare `Name`, whitespace around names
and values is insignificant, names and keyword values are case-insensitive.  A trailing decimal
number on a command name is its index (`RenderColorTarget1`); a command written without one gets
`index=None`, which readers take as index 0.  Keyword values (`Clear=color1`, `Draw=buffer`) come
out in their canonical spelling; names of parameters, passes and techniques come out as written,
and are resolved by the checker.  `Sel?A:B` choice values are validated option by option.

A command with an error is reported and left out of the result.
"""

from __future__ import annotations

import re

from ..diagnostics import Diagnostics, closest
from ..effect import ScriptCommand
from ..source import Span

G, T, P = "global", "technique", "pass"

# Value rules: ("name", what) a parameter/pass/technique name is required; ("optional", what) a
# name or nothing (nothing restores the host default); ("keywords", {keyword: largest index or
# None}) one of a fixed set ("" admits an empty value); ("empty",) no value; ("any",) free text.
_PARAMETER = "a parameter name"

# command: (scripts it may appear in, value rule, largest command index or None, loop role)
_COMMANDS = {
    "Technique": ({G}, ("name", "a technique name"), None, None),
    "Pass": ({T}, ("name", "a pass name"), None, None),
    "RenderColorTarget": ({T, P}, ("optional", "a render target"), 3, None),
    "RenderDepthStencilTarget": ({T, P}, ("optional", "a depth-stencil target"), None, None),
    "ClearSetColor": ({T, P}, ("name", _PARAMETER), None, None),
    "ClearSetDepth": ({T, P}, ("name", _PARAMETER), None, None),
    "ClearSetStencil": ({T, P}, ("name", _PARAMETER), None, None),
    "Clear": ({T, P}, ("keywords", {"Color": 3, "Depth": 0, "Stencil": 0}), None, None),
    "ScriptExternal": ({T, P}, ("keywords", {"": None, "Color": None, "Scene": None}), None, None),
    "ScriptSignature": ({T}, ("any",), None, None),
    "Draw": ({P}, ("keywords", {"Geometry": None, "Buffer": None, "Scene": None}), None, None),
    "RenderPort": ({P}, ("optional", "a light name"), None, None),
    "LoopByCount": ({T, P}, ("name", _PARAMETER), None, "open"),
    "LoopByType": ({T}, ("name", "an element type"), None, "open"),
    "LoopGetIndex": ({T, P}, ("name", _PARAMETER), None, "inner"),
    "LoopGetCount": ({T, P}, ("name", _PARAMETER), None, "inner"),
    "LoopUpdate": ({T, P}, ("any",), None, "inner"),
    "LoopEnd": ({T, P}, ("empty",), None, "close"),
    "GeometryList": ({T}, ("any",), None, None),
    "Hint": ({G, T, P}, ("any",), None, None),
}
_BY_LOWER = {name.lower(): name for name in _COMMANDS}

_IN = {G: "the global script", T: "a technique script", P: "a pass script"}
_BELONGS = {G: "the global script", T: "technique scripts", P: "pass scripts"}

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_INDEXED = re.compile(r"(.*?)(\d+)\Z", re.S)


class _Source:
    """Maps offsets in the script text to spans, precisely when the text is one plain literal."""

    def __init__(self, text: str, span: Span | None):
        self.span = span
        t = span.text if span is not None else ""
        self.exact = (len(t) >= 2 and t[0] == t[-1] == '"' and "\\" not in t and t[1:-1] == text)

    def at(self, offset: int, length: int) -> Span | None:
        if not self.exact or length <= 0:
            return self.span
        start = self.span.start + 1 + offset
        return Span(self.span.file, start, start + length)


def _alternatives(keywords: dict[str, int | None]) -> str:
    words = [k for k in keywords if k] + (["nothing"] if "" in keywords else [])
    text = words[0] if len(words) == 1 else ", ".join(words[:-1]) + " or " + words[-1]
    if any(keywords.values()):
        text += " (with an optional index)"
    return text


def _check_keyword(command: str, keywords: dict[str, int | None], value: str) -> tuple[str | None, str | None]:
    """(canonical keyword value, None) or (None, error message)."""
    by_lower = {k.lower(): k for k in keywords}
    word, digits = value, ""
    m = _INDEXED.match(value)
    if value.lower() not in by_lower and m:
        word, digits = m.group(1), m.group(2)
    canon = by_lower.get(word.lower())
    if canon is None:
        return None, f"{command}= expects {_alternatives(keywords)}, not '{value}'"
    if not digits:
        return canon, None
    largest = keywords[canon]
    if largest is None:
        return None, f"{command}={canon} takes no index"
    if int(digits) > largest:
        limit = "must be 0" if largest == 0 else f"must be between 0 and {largest}"
        return None, f"{command}={canon}: the index {limit}"
    return canon + str(int(digits)), None


def _check_value(command: str, rule: tuple, value: str) -> tuple[str | None, str | None]:
    """(value as stored, None) or (None, error message) for one value or one choice option."""
    kind = rule[0]
    if kind == "any":
        return value, None
    if kind == "empty":
        return (value, None) if not value else (None, f"{command} takes no value")
    if kind == "keywords":
        return _check_keyword(command, rule[1], value)
    if not value:
        return (value, None) if kind == "optional" else (None, f"{command}= needs {rule[1]}")
    if not _NAME.match(value):
        return None, f"{command}= expects {rule[1]}, not '{value}'"
    return value, None


def _check_choice(command: str, rule: tuple, value: str) -> tuple[str | None, str | None]:
    """A `Sel?Opt0:Opt1:...` value: the selector is a name and every option a valid value."""
    selector, _, rest = value.partition("?")
    selector = selector.strip()
    if not _NAME.match(selector):
        return None, f"{command}= has a malformed choice '{value}': expected Selector?Option0:Option1"
    options = []
    for option in rest.split(":"):
        checked, error = _check_value(command, rule, option.strip())
        if error:
            return None, error
        options.append(checked)
    return selector + "?" + ":".join(options), None


def _suggest(name: str) -> str | None:
    m = _INDEXED.match(name)
    base, digits = (m.group(1), m.group(2)) if m else (name, "")
    match = closest(base.lower(), _BY_LOWER)
    if not match:
        match = closest(name.lower(), _BY_LOWER)
        digits = ""
    if not match:
        return None
    canon = _BY_LOWER[match]
    return canon + digits if digits and _COMMANDS[canon][2] is not None else canon


def _pieces(text: str):
    """(offset, piece) of every non-empty `;`-separated command, whitespace stripped."""
    start = 0
    for part in text.split(";"):
        stripped = part.strip()
        if stripped:
            yield start + (len(part) - len(part.lstrip())), stripped
        start += len(part) + 1


def parse_script(text: str, span: Span | None, diags: Diagnostics, *, where: str) -> tuple[ScriptCommand, ...]:
    """The commands of one Script string found in `where` ("global", "technique" or "pass").

    `span` is where the string came from; when it is a single plain string literal the
    diagnostics point at the offending command inside it.  Errors go to `diags`
    (script-unknown-command, script-bad-index, script-misplaced, script-bad-value,
    script-unclosed-loop); the commands that have none are returned in order.
    """
    if where not in _IN:
        raise ValueError(f"where must be 'global', 'technique' or 'pass', not {where!r}")
    src = _Source(text, span)
    result: list[ScriptCommand | None] = []
    # positions in `result` of the loops not yet ended (None: a loop reported already)
    open_loops: list[int | None] = []

    for offset, piece in _pieces(text):
        name, eq, raw_value = piece.partition("=")
        name_text = name.rstrip()
        name_span = src.at(offset, len(name_text))
        value = raw_value.strip()
        value_offset = offset + len(name) + len(eq) + (len(raw_value) - len(raw_value.lstrip()))
        command_span = src.at(offset, len(piece))

        if not name_text:
            diags.error("script-unknown-command", "a Script command needs a name before '='", command_span)
            continue
        canon = _BY_LOWER.get(name_text.lower())
        index = None
        if canon is None and (m := _INDEXED.match(name_text)) and m.group(1).lower() in _BY_LOWER:
            canon, index = _BY_LOWER[m.group(1).lower()], int(m.group(2))
        if canon is None:
            suggestion = _suggest(name_text)
            hint = f"; did you mean '{suggestion}'?" if suggestion else ""
            diags.error("script-unknown-command", f"unknown Script command '{name_text}'{hint}", name_span)
            continue
        allowed, rule, largest, role = _COMMANDS[canon]
        if index is not None and (largest is None or index > largest):
            message = (f"{canon} takes no index" if largest is None
                       else f"{canon} index must be between 0 and {largest}")
            diags.error("script-bad-index", message, name_span)
            continue
        if where not in allowed:
            belongs = " and ".join(_BELONGS[w] for w in (G, T, P) if w in allowed)
            diags.error("script-misplaced", f"{canon} is not allowed in {_IN[where]}; it belongs in {belongs}",
                        name_span)
            continue
        if role == "inner" and not open_loops:
            diags.error("script-misplaced", f"{canon} is only allowed between LoopByCount and LoopEnd", name_span)
            continue
        if role == "close" and not open_loops:
            diags.error("script-misplaced", "LoopEnd without a matching LoopByCount", name_span)
            continue

        if "?" in value and rule[0] != "any":
            stored, error = _check_choice(canon, rule, value)
        else:
            stored, error = _check_value(canon, rule, value)
        if error:
            diags.error("script-bad-value", error, src.at(value_offset, len(value)) if value else command_span)
        # a loop command with a bad value still opens or closes its loop, so that one mistake
        # is one error
        if role == "open":
            open_loops.append(None if error else len(result))
        elif role == "close":
            open_loops.pop()
        if not error:
            result.append(ScriptCommand(canon, index, stored, command_span))

    for position in open_loops:
        if position is not None:
            opener = result[position]
            diags.error("script-unclosed-loop", f"{opener.command} without a matching LoopEnd", opener.span)
            result[position] = None
    return tuple(c for c in result if c is not None)
