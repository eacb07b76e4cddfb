#!/usr/bin/python3
"""Nothing in the repository cites a document it does not contain: every *.md file a
tracked file mentions exists (from the repository's root or the citing file's
directory), except the outputs scripts write at run time (listed below).

    doc_references_test.py SOURCE_DIR
Exit 77 (ctest: skipped) when SOURCE_DIR is not a git checkout (a tarball).
"""
import os
import re
import subprocess
import sys

root = os.path.abspath(sys.argv[1])
try:
    files = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True,
                           check=True).stdout.split()
except (OSError, subprocess.CalledProcessError):
    print("skipped: not a git checkout")
    sys.exit(77)
# Files scripts write (reproduction/, bench/): cited as outputs, not as documents.
WRITTEN = {"report.md", "reproduction.md", "$WORK/table.md", "$WORK/body.md", "WORK/table.md", "WORK/body.md"}
pattern = re.compile(r"\$?[A-Za-z0-9_./-]*[A-Za-z0-9_]\.md\b")
missing = []
for name in files:
    path = os.path.join(root, name)
    if not os.path.isfile(path) or name.startswith("bench/results/"):
        continue
    try:
        text = open(path, encoding="utf-8").read()
    except UnicodeDecodeError:
        continue
    for line_number, line in enumerate(text.splitlines(), 1):
        for cited in pattern.findall(line):
            # A written file under any directory (the campaign's <out>/<profile>/report.md).
            if cited in WRITTEN or os.path.basename(cited) in WRITTEN or cited.startswith(("$", "OUT/", "DOC_DIR/")):
                continue
            here = os.path.join(os.path.dirname(path), cited)
            if not (os.path.exists(os.path.join(root, cited)) or os.path.exists(here)):
                missing.append(f"{name}:{line_number}: cites {cited}, which the repository does not contain")
if missing:
    sys.exit("\n".join(missing))
print(f"doc references: {len(files)} files, every cited .md exists")
