"""report.md -> a self-contained report.html: python3-markdown, images as base64 data URIs."""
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


def to_html(md_text: str, roots: list[Path], title: str) -> str:
    """Converts the Markdown; every image found under one of `roots` is embedded."""
    body = markdown.markdown(md_text, extensions=["tables", "sane_lists"], output_format="html5")

    def embed(m: re.Match) -> str:
        uri = _data_uri(m.group(2), roots)
        return m.group(0) if uri is None else m.group(1) + uri + m.group(3)

    body = IMG.sub(embed, body)
    return (f"<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            f"<title>{html.escape(title)}</title>\n<style>{CSS}</style>\n</head>\n<body>\n"
            f"{body}\n</body>\n</html>\n")
