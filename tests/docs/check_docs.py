#!/usr/bin/env python3
"""Checks README.md and docs/*.md against the repository and the built CLI.

  check_docs.py SOURCE_DIR EIGENHAND_BINARY [--only FILE.md ...] [--no-run]

1. Every relative link ([text](path) or [text](path#anchor)) resolves to a
   file of the repository, and an anchor to a heading of the target page.
2. Every repository path named in inline code (`designs/...`, `tools/...`,
   ...) exists, unless it holds a placeholder (upper-case word, *, <, {).
3. In a copy of the repository (a temporary folder whose build/eigenhand is
   the binary under test), in page order:
     <!-- file: PATH -->     the next fenced block is written to PATH;
     <!-- run -->            the next fenced sh block runs with bash -eo pipefail;
     <!-- run-with: CMD -->  CMD runs in place of the next fenced block (a
                             smaller version of a long command);
     <!-- check: CMD -->     CMD runs where it stands (no block follows): an
                             assertion on what the blocks before it wrote.
   A block that exits non-zero or runs longer than 120 s fails the check.
Exit code 0 when everything holds, 1 otherwise (each failure on stderr).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

MARKER = re.compile(r"^<!--\s*(run-with:|file:|check:|run)\s*(.*?)\s*-->\s*$")
FENCE = re.compile(r"^```(\w*)\s*$")
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
CODE = re.compile(r"`([^`\n]+)`")
REPO_DIRS = ("designs/", "pools/", "examples/", "tools/", "lib/", "solvers/", "tests/", "docs/", ".ci/")
SKIP_COPY = {".git", "build", "__pycache__"}


def slug(heading):
    """The anchor a Markdown renderer derives from a heading (GitHub's rule)."""
    s = heading.strip().lower()
    s = re.sub(r"[^\w\- ]", "", s)
    return s.replace(" ", "-")


def headings(path):
    out, fenced = set(), False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("```"):
                fenced = not fenced
            elif not fenced and line.startswith("#"):
                out.add(slug(line.lstrip("#")))
    return out


def pages(source):
    docs = os.path.join(source, "docs")
    names = ["README.md"] + sorted("docs/" + n for n in os.listdir(docs) if n.endswith(".md"))
    return [n for n in names if os.path.isfile(os.path.join(source, n))]


def check_links(source, page, text, errors):
    base = os.path.dirname(os.path.join(source, page))
    fenced = False
    for lineno, line in enumerate(text.splitlines(), 1):
        if line.startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            continue
        for target in LINK.findall(line):
            if re.match(r"^[a-z]+:", target):
                continue  # http:, https:, mailto:
            path, _, anchor = target.partition("#")
            full = os.path.normpath(os.path.join(base, path)) if path else os.path.join(source, page)
            if not os.path.exists(full):
                errors.append(f"{page}:{lineno}: link '{target}': no such file")
            elif anchor and full.endswith(".md") and anchor not in headings(full):
                errors.append(f"{page}:{lineno}: link '{target}': no heading '{anchor}' in {os.path.relpath(full, source)}")
        for code in CODE.findall(line):
            for word in code.split():
                word = word.rstrip(".,;:)")
                if not word.startswith(REPO_DIRS) or re.search(r"[*<{$]|\b[A-Z][A-Z0-9_]+\b|\.\.\.", word):
                    continue
                if not os.path.exists(os.path.join(source, word)):
                    errors.append(f"{page}:{lineno}: path '{word}' does not exist")


def copy_tree(source, dest):
    for entry in os.listdir(source):
        if entry in SKIP_COPY or entry.startswith(("build-", "sweep-sdm4f")):  # builds and sweep outputs
            continue
        src = os.path.join(source, entry)
        if os.path.isdir(src):
            shutil.copytree(src, os.path.join(dest, entry), symlinks=True,
                            ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, os.path.join(dest, entry))


def blocks(text):
    """(line, kind, argument, body) for every marked fenced block, in order."""
    lines = text.splitlines()
    i, out = 0, []
    while i < len(lines):
        m = MARKER.match(lines[i])
        if not m:
            i += 1
            continue
        kind, arg, start = m.group(1).rstrip(":"), m.group(2), i + 1
        if kind == "check":
            out.append((start, kind, arg, "", ""))
            i += 1
            continue
        j = i + 1
        while j < len(lines) and not FENCE.match(lines[j]):
            j += 1
        k = j + 1
        while k < len(lines) and not lines[k].startswith("```"):
            k += 1
        out.append((start, kind, arg, FENCE.match(lines[j]).group(1) if j < len(lines) else "", "\n".join(lines[j + 1:k]) + "\n"))
        i = k + 1
    return out


def run_blocks(source, binary, page, text, work, errors):
    for line, kind, arg, lang, body in blocks(text):
        where = f"{page}:{line}"
        if kind == "file":
            path = os.path.join(work, arg)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(body)
            continue
        script = arg if kind in ("run-with", "check") else body
        if kind == "run" and lang not in ("sh", "bash"):
            errors.append(f"{where}: a run marker must precede a sh block, not '{lang}'")
            continue
        t0 = time.monotonic()
        try:
            p = subprocess.run(["bash", "-eo", "pipefail", "-c", script], cwd=work, capture_output=True, text=True,
                               timeout=120, env=dict(os.environ, EIGENHAND=os.path.join(work, "build", "eigenhand")))
        except subprocess.TimeoutExpired:
            errors.append(f"{where}: ran longer than 120 s: {script.strip()}")
            continue
        took = time.monotonic() - t0
        print(f"{where}: exit {p.returncode} in {took:.1f} s", flush=True)
        if p.returncode != 0 and kind == "check":
            errors.append(f"{where}: check failed: {script.strip()}\n{p.stdout[-2000:]}{p.stderr[-2000:]}")
        elif p.returncode != 0:
            errors.append(f"{where}: exit code {p.returncode}: {script.strip()}\n{p.stdout[-2000:]}{p.stderr[-2000:]}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("source")
    ap.add_argument("binary")
    ap.add_argument("--only", nargs="*", help="pages to check (default: README.md and docs/*.md)")
    ap.add_argument("--skip", nargs="*", default=[], help="pages to leave out (checked by a test of their own)")
    ap.add_argument("--no-run", action="store_true", help="check links and paths only")
    a = ap.parse_args()
    source = os.path.abspath(a.source)
    errors = []
    todo = [p for p in (a.only or pages(source)) if p not in a.skip]
    work = tempfile.mkdtemp(prefix="eigenhand-docs-")
    try:
        if not a.no_run:
            copy_tree(source, work)
            os.makedirs(os.path.join(work, "build"))
            os.symlink(os.path.abspath(a.binary), os.path.join(work, "build", "eigenhand"))
        for page in todo:
            with open(os.path.join(source, page), encoding="utf-8") as f:
                text = f.read()
            check_links(source, page, text, errors)
            if not a.no_run:
                run_blocks(source, a.binary, page, text, work, errors)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    for e in errors:
        print(e, file=sys.stderr)
    print(f"check_docs: {len(todo)} pages, {len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
