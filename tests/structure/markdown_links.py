#!/usr/bin/python3
"""Every relative link of the documentation resolves: each [text](path), [text](path#anchor), ![alt](path),
[label]: path and <img src=...>/<a href=...> in a Markdown file names a file or folder that exists, and an
anchor names a heading of the file it points into (GitHub's slugs: lower case, punctuation dropped, spaces to
hyphens, a repeated heading -1, -2, ...). Links to http(s), mailto and other schemes are skipped, and so is
everything inside code (fenced blocks and `spans`), where a bracket is text, not a link.

Usage: markdown_links.py ROOT [--untracked]. The files are the tracked *.md of ROOT's git checkout (with
--untracked also the files git would add, for a page not yet committed); where ROOT is not the top of a checkout
(an installed documentation folder, a source archive), every *.md under ROOT outside build trees. Exit status 1 names each broken
link as file:line: target (what is wrong)."""
import os
import pathlib
import re
import subprocess
import sys
import urllib.parse

root = pathlib.Path(sys.argv[1]).resolve()
untracked = "--untracked" in sys.argv[2:]


def git(*args):
    return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, check=True).stdout


def markdown_files():
    try:
        # A folder inside some other checkout (an install prefix under a work tree) is not a checkout of its own.
        if pathlib.Path(git("rev-parse", "--show-toplevel").strip()).resolve() != root:
            raise ValueError
        # In a checkout, only the tracked files: a build folder or a run folder's report.md is not documentation.
        listed = git("ls-files", "-z", *(["--cached", "--others", "--exclude-standard"] if untracked else []),
                     "--", "*.md")
        return sorted({root / p for p in listed.split("\0") if p and (root / p).is_file()})
    except (OSError, ValueError, subprocess.CalledProcessError):
        # Not a checkout: every page under ROOT but those of a build tree (a folder with a CMakeCache.txt).
        pages = []
        for folder, subfolders, names in os.walk(root):
            if "CMakeCache.txt" in names:
                subfolders[:] = []
                continue
            subfolders[:] = [d for d in subfolders if d != ".git"]
            pages += [pathlib.Path(folder) / n for n in names if n.endswith(".md")]
        return sorted(pages)


FENCE = re.compile(r"^ {0,3}(`{3,}|~{3,})")
CODE_SPAN = re.compile(r"(`+)(.+?)\1")
# [text](target "title"): the text may hold one level of brackets ([`a[0]`](b) once its code is blanked).
INLINE = re.compile(r"!?\[(?:[^\[\]]|\[[^\[\]]*\])*\]\(\s*(<[^>]*>|[^()\s]+)(?:\s+(?:\"[^\"]*\"|'[^']*'))?\s*\)")
REFERENCE = re.compile(r"^ {0,3}\[[^\]]+\]:\s*(<[^>]*>|\S+)")
HTML = re.compile(r"<(?:img|a)\b[^>]*?\b(?:src|href)\s*=\s*[\"']([^\"']+)[\"']", re.I)
HEADING = re.compile(r"^ {0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
HTML_ANCHOR = re.compile(r"<a\b[^>]*?\b(?:name|id)\s*=\s*[\"']([^\"']+)[\"']", re.I)


def outside_fences(text):
    """(line number, line) of every line outside fenced code blocks."""
    fence = None
    for number, line in enumerate(text.splitlines(), 1):
        opening = FENCE.match(line)
        if fence:
            if opening and opening.group(1)[0] == fence[0] and len(opening.group(1)) >= len(fence):
                fence = None
            continue
        if opening:
            fence = opening.group(1)
            continue
        yield number, line


def prose_lines(text):
    """(line number, the line with its code spans blanked), outside fenced code blocks."""
    for number, line in outside_fences(text):
        yield number, CODE_SPAN.sub(lambda m: "x" * len(m.group(0)), line)


def slug(heading):
    """GitHub's anchor for a heading's text: its rendered text, lower case, with every character that is not a
    letter, digit, space, hyphen or underscore dropped and each space made a hyphen."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link in a heading anchors by its text
    text = re.sub(r"<[^>]+>", "", text)
    text = text.replace("`", "").replace("*", "")
    text = re.sub(r"[^\w\- ]", "", text.strip().lower())
    return text.replace(" ", "-")


anchors_of = {}


def anchors(path):
    if path not in anchors_of:
        found, seen = set(), {}
        for _, line in outside_fences(path.read_text(encoding="utf-8")):
            found.update(HTML_ANCHOR.findall(line))
            heading = HEADING.match(line)
            if heading:
                base = slug(heading.group(2))
                n = seen.get(base, 0)
                seen[base] = n + 1
                found.add(base if n == 0 else f"{base}-{n}")
        anchors_of[path] = found
    return anchors_of[path]


def targets(text):
    for number, line in prose_lines(text):
        for match in INLINE.finditer(line):
            yield number, match.group(1)
        reference = REFERENCE.match(line)
        if reference:
            yield number, reference.group(1)
        for match in HTML.finditer(line):
            yield number, match.group(1)


files = markdown_files()
broken, links = [], 0
for md in files:
    for number, target in targets(md.read_text(encoding="utf-8")):
        target = target.strip("<>")
        if re.match(r"[A-Za-z][A-Za-z0-9+.-]*:", target):  # http:, https:, mailto:, ...
            continue
        links += 1
        path, _, anchor = target.partition("#")
        where = f"{md.relative_to(root)}:{number}: {target}"
        resolved = (md.parent / urllib.parse.unquote(path)).resolve() if path else md
        if path.startswith("/"):
            broken.append(f"{where} (an absolute path: links must be relative)")
        elif not resolved.exists():
            broken.append(f"{where} (no such file or folder)")
        elif anchor and resolved.is_file() and resolved.suffix == ".md":
            if urllib.parse.unquote(anchor) not in anchors(resolved):
                broken.append(f"{where} (no heading of {resolved.relative_to(root) if resolved.is_relative_to(root) else resolved} has this anchor)")
        elif not resolved.is_relative_to(root):
            broken.append(f"{where} (outside {root})")

if broken:
    print("\n".join(broken))
    sys.exit(f"FAIL: {len(broken)} of {links} relative links in {len(files)} Markdown files do not resolve")
print(f"ok: {links} relative links in {len(files)} Markdown files resolve")
