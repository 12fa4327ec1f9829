#!/usr/bin/env python3
"""Checks every relative link of the project's Markdown: README.md,
ARCHITECTURE.md, docs/ and data/README.md. A link's file (or folder) must
exist, and a `#anchor` must be a heading of the page it points to (the
repository host's rule: lower case, punctuation dropped, spaces to hyphens,
a repeated heading numbered -1, -2, ...). Links to other sites are not
fetched (no network here); the check names them. Links inside code are not
links. Exit status 1 with one line per broken link.

    python3 scripts/check_links.py [FILE ...]
"""
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def prose(text, inline=True):
    """The text with fenced code blocks (and, with inline, inline code)
    blanked, line numbers kept."""
    out, fence = [], None
    for line in text.splitlines():
        m = re.match(r"^\s*(```+|~~~+)", line)
        if fence:
            out.append("")
            if m and m.group(1)[0] == fence[0] and len(m.group(1)) >= len(fence):
                fence = None
            continue
        if m:
            fence = m.group(1)
            out.append("")
            continue
        out.append(re.sub(r"(`+)(?:(?!\1).)+?\1", lambda c: " " * len(c.group(0)), line) if inline else line)
    return out


def slug(heading):
    text = re.sub(r"`([^`]*)`", r"\1", heading)
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", text)
    text = re.sub(r"<[^>]+>", "", text).strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path):
    seen, out = {}, set()
    for line in prose(path.read_text(encoding="utf-8"), inline=False):
        m = HEADING.match(line)
        if not m:
            continue
        s = slug(m.group(2))
        n = seen.get(s, 0)
        seen[s] = n + 1
        out.add(s if n == 0 else f"{s}-{n}")
    for m in re.finditer(r'<a\s+(?:name|id)="([^"]+)"', path.read_text(encoding="utf-8")):
        out.add(m.group(1))
    return out


def pages():
    found = [ROOT / "README.md", ROOT / "ARCHITECTURE.md", ROOT / "data" / "README.md"]
    found += sorted((ROOT / "docs").rglob("*.md"))
    return [p for p in found if p.exists()]


def check(files):
    broken, external, count = [], set(), 0
    cache = {}
    for page in files:
        for number, line in enumerate(prose(page.read_text(encoding="utf-8")), 1):
            for m in LINK.finditer(line):
                target = m.group(1)
                count += 1
                where = f"{page.relative_to(ROOT)}:{number}"
                if re.match(r"^[a-z][a-z0-9+.-]*:", target):
                    external.add(target)
                    continue
                path_part, _, anchor = target.partition("#")
                dest = (page.parent / path_part).resolve() if path_part else page
                if not dest.exists():
                    broken.append(f"{where}: {target}: no such file")
                    continue
                if anchor and dest.suffix == ".md":
                    if dest not in cache:
                        cache[dest] = anchors(dest)
                    if anchor not in cache[dest]:
                        broken.append(f"{where}: {target}: no heading #{anchor} in {dest.relative_to(ROOT)}")
    return broken, external, count


def main(argv):
    files = [Path(a).resolve() for a in argv] or pages()
    broken, external, count = check(files)
    for b in broken:
        print(b)
    print(f"links: {count} in {len(files)} pages, {len(broken)} broken"
          f" ({len(external)} to other sites, not fetched)")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
