#!/usr/bin/env bash
# Keeps two kinds of words out of every tracked file (docs/writing-docs.md):
#   - numbered references to a tracker's items (the word and a number, or a
#     '#' then digits: not a colour or an anchor; the patterns are below);
#   - paths to folders beside the checkout, which a user's clone does not have
#     (the patterns are below).
# Usage: check_words.sh SOURCE_DIR. Lists every hit as FILE:LINE: text; exit 1 if any.
set -euo pipefail
cd "${1:?usage: check_words.sh SOURCE_DIR}"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  list() { git ls-files -z; }
else
  list() { find . -type f -not -path './build*' -not -path './.git/*' -print0; }
fi
# Skipped: binary data and meshes; the fuzz inputs (tests/fuzz/regressions and
# seeds, kept byte for byte as the fuzzers found or were given them); this file.
pattern='([Ii]ssues? ?#?[0-9]+|(^|[^&[:alnum:]_/#])#[0-9]+([^[:alnum:]_]|$)|\.\./shared|shared/design)'
# Allowed: an upstream project's own bug tracker, and test data that holds a '#'.
allowed='(FCL|MuJoCo|assimp|urdfdom|TinyXML|Eigen|Qhull|Ipopt|NLopt|CGAL) issues? #?[0-9]|"odd: id #1"'
hits=$(list | grep -z -v -E '\.(png|svg|obj|ply|stl|off|bin)$|^(\./)?tests/fuzz/(regressions|seeds)/|^(\./)?tests/docs/check_words\.sh$' \
  | xargs -0 grep -n -I -E "$pattern" -- 2>/dev/null | grep -v -E "$allowed" || true)
if [ -n "$hits" ]; then
  printf '%s\n' "$hits"
  echo "check_words: $(printf '%s\n' "$hits" | wc -l) lines name work items or files outside the repository" >&2
  exit 1
fi
echo "check_words: clean"
