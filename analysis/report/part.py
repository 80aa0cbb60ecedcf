"""What a section of the report made: its Markdown, and the tables and figures it shows, kept
by name for the writer to save. Sections save nothing themselves."""
from __future__ import annotations

from dataclasses import dataclass, field

from matplotlib.figure import Figure

FIGURES = "figures"
TABLES = "tables"


@dataclass
class Part:
    lines: list[str] = field(default_factory=list)
    tables: dict[str, str] = field(default_factory=dict)
    figures: dict[str, Figure] = field(default_factory=dict)

    def table(self, name: str, text: str) -> str:
        """Keeps tables/NAME.md; returns its text, to show in the report too."""
        if name in self.tables:
            raise ValueError(f"table {name} made twice")
        self.tables[name] = text
        return text

    def figure(self, name: str, fig: Figure) -> str:
        """Keeps figures/NAME.png (and .svg); returns the report's link to the PNG."""
        if name in self.figures:
            raise ValueError(f"figure {name} made twice")
        self.figures[name] = fig
        return f"{FIGURES}/{name}.png"

    def add(self, *lines: str) -> None:
        self.lines.extend(lines)

    def extend(self, other: "Part") -> None:
        """Appends another part's text and takes over what it made."""
        self.lines.extend(other.lines)
        for name, text in other.tables.items():
            self.table(name, text)
        for name, fig in other.figures.items():
            self.figure(name, fig)

    @property
    def text(self) -> str:
        return "\n".join(self.lines)
