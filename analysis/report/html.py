"""report.md -> a self-contained report.html: python3-markdown, a table of contents linking every
section, images as base64 data URIs."""
from __future__ import annotations

import base64
import html
import re
from pathlib import Path

import markdown

CSS = """
body { font-family: system-ui, -apple-system, 'Segoe UI', sans-serif; max-width: 72rem;
       margin: 2rem auto; padding: 0 1rem; line-height: 1.45; color: #222; }
table { border-collapse: collapse; margin: 0.8rem 0; font-size: 0.85rem; }
th, td { border: 1px solid #ccc; padding: 0.25rem 0.5rem; }
th { background: #f3f3f3; }
tr:nth-child(even) td { background: #fafafa; }
img { max-width: 100%; height: auto; }
code { background: #f3f3f3; padding: 0 0.2rem; border-radius: 3px; }
h1, h2, h3 { line-height: 1.2; }
nav.toc { border: 1px solid #ddd; background: #fafafa; padding: 0.5rem 1rem; margin: 1rem 0; }
nav.toc ul { margin: 0.2rem 0; padding-left: 1.2rem; }
"""
IMG = re.compile(r'(<img\b[^>]*?\bsrc=")([^"]+)(")')


def _data_uri(src: str, roots: list[Path]) -> str | None:
    if src.startswith(("data:", "http:", "https:")):
        return None
    for root in roots:
        path = (root / html.unescape(src))
        if path.is_file():
            return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")
    return None


H1_END = re.compile(r"</h1>\n")


def _with_contents(body: str, toc: str) -> str:
    """The table of contents after the title (sections 1 to 6 and their subsections)."""
    nav = f'<nav class="toc">\n<strong>Contents</strong>\n{toc}</nav>\n'
    return H1_END.sub(lambda m: m.group(0) + nav, body, count=1)


def to_html(md_text: str, roots: list[Path], title: str) -> str:
    """Converts the Markdown; every image found under one of `roots` is embedded."""
    converter = markdown.Markdown(extensions=["tables", "sane_lists", "toc"], output_format="html5",
                                  extension_configs={"toc": {"toc_depth": "2-3"}})
    body = _with_contents(converter.convert(md_text), converter.toc)

    def embed(m: re.Match) -> str:
        uri = _data_uri(m.group(2), roots)
        return m.group(0) if uri is None else m.group(1) + uri + m.group(3)

    body = IMG.sub(embed, body)
    return (f"<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>{html.escape(title)}</title>\n<style>{CSS}</style>\n</head>\n<body>\n"
            f"{body}\n</body>\n</html>\n")
