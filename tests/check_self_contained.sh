#!/usr/bin/env bash
# The repository stands alone: no file refers to anything outside it. Fails on
#  - a relative path that climbs out of the repository (../ beyond its root);
#  - a Markdown file named anywhere (foo.md, docs/foo.md) that no file of the repository is;
#  - the names of the references the project was started from, which a clone does not have.
# Usage: check_self_contained.sh SOURCE_DIR. Prints each offending line; exit 1 when there is one.
set -euo pipefail
cd "$1"
self=tests/check_self_contained.sh
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard | grep -vxF "$self")
else
  mapfile -t files < <(find . -type f -not -path './build*' -not -path './.git/*' -not -path './.node/*' \
                       -not -path './out/*' | sed 's|^\./||' | grep -vxF "$self")
fi
/usr/bin/env python3 - "${files[@]}" <<'PY'
import os, re, sys
files = [f for f in sys.argv[1:] if os.path.isfile(f)]
root = os.path.realpath(".")
known = set(files) | {os.path.basename(f) for f in files}
climb = re.compile(r"(?:\.\./)+[A-Za-z0-9_.-]+")
markdown = re.compile(r"(?<![A-Za-z0-9_./-])([A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md)\b")
outside = re.compile(r"\b(CONTRACT|ERRATA|LINK-DESIGN|STACK\.md|PRINTING\.md)\b|/shared/")
bad = 0
for f in files:
    try:
        text = open(f, encoding="utf-8").read()
    except (UnicodeDecodeError, OSError):
        continue  # binary files (figures, fonts) name nothing
    for n, line in enumerate(text.splitlines(), 1):
        why = []
        for m in climb.finditer(line):
            target = os.path.realpath(os.path.join(os.path.dirname(f), m.group(0)))
            if not (target == root or target.startswith(root + os.sep)):
                why.append(f"{m.group(0)} leaves the repository")
        for m in markdown.finditer(line):
            name = m.group(1).lstrip("./")
            if name not in known and os.path.normpath(os.path.join(os.path.dirname(f), name)) not in known:
                why.append(f"{m.group(1)} is no file of the repository")
        if outside.search(line):
            why.append("names a reference outside the repository")
        for w in why:
            print(f"{f}:{n}: {w}: {line.strip()[:160]}")
            bad = 1
sys.exit(bad)
PY
