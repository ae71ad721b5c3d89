"""Source files and spans.

A `Span` is a character range in one `SourceFile`; line and column are computed on demand, so
making spans is cheap and every stage can carry them.  `#line` directives register a remapping on
the file, which `SourceFile.location` applies, so diagnostics report what the user's build system
expects.
"""

from __future__ import annotations

import bisect
import errno
import os
import re
from dataclasses import field

from .dataclass_cache import dataclass

_LINE_BREAK = re.compile(r"\r\n|\r|\n")

# The largest file fxc reads.  A 10 MB effect compiles in time about proportional to its size
# (bench/large_input.py) but needs about 170 MB of memory per MB of code; the preprocessor's
# output limit (5,000,000 tokens, some 20 MB of dense code) ends larger compiles with a diagnostic,
# and this bound keeps a huge file (of comments, say) from being read at all.
MAX_FILE_BYTES = 64 << 20


class SourceFile:
    """One file's decoded text with a line index.  Identity is the object itself."""

    __slots__ = ("id", "path", "name", "text", "_line_starts", "_line_remaps")

    def __init__(self, id: int, path: str, text: str, name: str | None = None):
        self.id = id
        self.path = path
        self.name = name if name is not None else path
        self.text = text
        self._line_starts: list[int] | None = None
        # (physical_line, reported_line, reported_name), sorted by physical line
        self._line_remaps: list[tuple[int, int, str]] = []

    def __repr__(self) -> str:
        return f"SourceFile({self.name!r})"

    @property
    def line_starts(self) -> list[int]:
        if self._line_starts is None:
            starts = [0]
            starts.extend(m.end() for m in _LINE_BREAK.finditer(self.text))
            self._line_starts = starts
        return self._line_starts

    def physical_line_col(self, offset: int) -> tuple[int, int]:
        """1-based physical line and column of a character offset."""
        starts = self.line_starts
        i = bisect.bisect_right(starts, offset) - 1
        return i + 1, offset - starts[i] + 1

    def add_line_remap(self, physical_line: int, reported_line: int, reported_name: str | None) -> None:
        """From `physical_line` on, report lines as `reported_line`, ... (a `#line` directive)."""
        name = reported_name if reported_name is not None else self.location_of_line(physical_line)[0]
        self._line_remaps.append((physical_line, reported_line, name))
        self._line_remaps.sort(key=lambda r: r[0])

    def location_of_line(self, physical_line: int) -> tuple[str, int]:
        name, reported = self.name, physical_line
        for phys, rep, n in self._line_remaps:
            if phys <= physical_line:
                name, reported = n, rep + (physical_line - phys)
        return name, reported

    def location(self, offset: int) -> tuple[str, int, int]:
        """(reported file name, line, column) of an offset, after `#line` remaps."""
        line, col = self.physical_line_col(offset)
        name, reported = self.location_of_line(line)
        return name, reported, col

    def line_text(self, line: int) -> str:
        """The text of a 1-based physical line, without its line break."""
        starts = self.line_starts
        if not 1 <= line <= len(starts):
            return ""
        start = starts[line - 1]
        end = starts[line] if line < len(starts) else len(self.text)
        return self.text[start:end].rstrip("\r\n")


@dataclass(frozen=True, slots=True)
class Span:
    """Characters [start, end) of `file`."""

    file: SourceFile
    start: int
    end: int

    def to(self, other: "Span") -> "Span":
        """The span covering self and other when both lie in one file, else self."""
        if other.file is not self.file:
            return self
        return Span(self.file, min(self.start, other.start), max(self.end, other.end))

    @property
    def text(self) -> str:
        return self.file.text[self.start:self.end]

    def location(self) -> tuple[str, int, int]:
        return self.file.location(self.start)

    def __repr__(self) -> str:
        name, line, col = self.location()
        return f"<{os.path.basename(name)}:{line}:{col}>"


def decode(data: bytes) -> str:
    """Effects are UTF-8 (with or without BOM) or, in old files, Windows-1252/Latin-1."""
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1")


@dataclass
class SourceManager:
    """Owns every SourceFile of one compilation and reads each path once."""

    files: list[SourceFile] = field(default_factory=list)
    _by_path: dict[str, SourceFile] = field(default_factory=dict)

    def add(self, path: str, text: str, name: str | None = None) -> SourceFile:
        """Register text held in memory (a leading BOM is dropped, as `decode` drops it)."""
        if text.startswith("\ufeff"):
            text = text[1:]
        f = SourceFile(len(self.files), path, text, name)
        self.files.append(f)
        self._by_path[path] = f
        return f

    def load(self, path: str) -> SourceFile:
        """Read and decode a file (OSError propagates to the caller, who reports it; a file of
        more than MAX_FILE_BYTES is refused unread, as EFBIG)."""
        key = os.path.normpath(os.path.abspath(path))
        f = self._by_path.get(key)
        if f is None:
            with open(path, "rb") as fh:
                size = os.fstat(fh.fileno()).st_size
                if size > MAX_FILE_BYTES:
                    raise OSError(errno.EFBIG, f"file too large ({size} bytes; fxc reads effects of at most "
                                  f"{MAX_FILE_BYTES >> 20} MiB)", path)
                text = decode(fh.read(size + 1) if size else fh.read(MAX_FILE_BYTES + 1))  # pipes report 0
            f = SourceFile(len(self.files), key, text, path)
            self.files.append(f)
            self._by_path[key] = f
        return f
