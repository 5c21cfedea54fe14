#!/usr/bin/env python3
"""Does every relative link and image of the documentation lead to a file or folder that exists?

    tests/tools/check_links.py [SOURCE_DIR]

Reads README.md and every .md file under docs/, tests/ and scenes/: Markdown links [text](path) and images
![alt](path) (an optional "title" after the path is allowed), reference definitions [label]: path, and HTML
<img src="path">. Web and mail addresses (http:, https:, mailto:) are not followed; a #anchor is cut off
(a bare #anchor is the page itself); a path is taken relative to the file it is written in. Fenced code
blocks and `inline code` are skipped: they show text, not links. Prints every target that does not exist
(file:line: the link) and exits 1; exits 0 when there is none.
"""
import pathlib
import re
import sys
import urllib.parse

PAGES = ["README.md"]
FOLDERS = ["docs", "tests", "scenes"]

INLINE = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]*)>?(?:\s+\"[^\"]*\")?\s*\)")
DEFINITION = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S*?)>?(?:\s+\"[^\"]*\")?\s*$")
IMG = re.compile(r"<img\s[^>]*?src\s*=\s*[\"']([^\"']*)[\"']", re.IGNORECASE)
CODE_SPAN = re.compile(r"(`+).*?\1")
FENCE = re.compile(r"^\s{0,3}(```|~~~)")
EXTERNAL = ("http:", "https:", "mailto:")


def pages(root: pathlib.Path) -> list[pathlib.Path]:
    found = [root / p for p in PAGES if (root / p).is_file()]
    for folder in FOLDERS:
        found += sorted((root / folder).rglob("*.md"))
    return found


def targets(text: str):
    """(line number, target) of every link outside code."""
    fence = None
    for number, line in enumerate(text.splitlines(), 1):
        m = FENCE.match(line)
        if m:
            fence = None if fence == m.group(1) else (fence or m.group(1))
            continue
        if fence:
            continue
        line = CODE_SPAN.sub("", line)
        for pattern in (INLINE, IMG):
            for link in pattern.finditer(line):
                yield number, link.group(1)
        definition = DEFINITION.match(line)
        if definition:
            yield number, definition.group(1)


def broken(page: pathlib.Path, target: str) -> bool:
    if target.lower().startswith(EXTERNAL):
        return False
    path = urllib.parse.unquote(target.split("#", 1)[0])
    if not path:
        return not target.startswith("#")  # an empty target is a mistake; a bare #anchor is this page
    return not (page.parent / path).exists()


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parents[2]).resolve()
    files = pages(root)
    problems, links = [], 0
    for page in files:
        for number, target in targets(page.read_text(encoding="utf-8")):
            links += 1
            if broken(page, target):
                problems.append(f"{page.relative_to(root)}:{number}: ({target}) leads nowhere")
    print("\n".join(problems) if problems else f"{len(files)} pages, {links} links: every relative link resolves")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
