#!/usr/bin/env bash
# include-what-you-use (Debian's iwyu) over the build's compile_commands.json: prints,
# per source file, the includes to add and to remove. It changes no file; apply what it
# says by hand (it cannot know forwarding headers kept on purpose, see ARCHITECTURE.md).
#   scripts/iwyu.sh [--build DIR] [PATH_REGEX]    e.g. scripts/iwyu.sh 'scenarios/|analysis/'
# The build directory (default build/) must have been configured (CMake writes
# compile_commands.json there: CMAKE_EXPORT_COMPILE_COMMANDS is on). Runs at nice 19 on
# two processes; the output goes to stdout, the summary of files with findings last.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=$here/build
if [[ ${1:-} == --build ]]; then build=$(cd "$2" && pwd); shift 2; fi
filter=${1:-.}
command -v iwyu_tool >/dev/null || { echo "iwyu.sh: iwyu_tool not found (Debian: apt-get install iwyu)" >&2; exit 2; }
[[ -f $build/compile_commands.json ]] || { echo "iwyu.sh: no $build/compile_commands.json (configure with cmake first)" >&2; exit 2; }

# iwyu is clang: drop GCC's tuning options from a copy of the database, keep the rest,
# and only the translation units of this tree that match the filter (not build/, not
# the fuzz targets, which need clang's libFuzzer flags).
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$build/compile_commands.json" "$work/compile_commands.json" "$here" "$filter" <<'PY'
import json, re, shlex, sys
source, target, root, pattern = sys.argv[1:]
gcc_only = re.compile(r"^(--param|-mtune=|-march=|-m(no-)?[a-z0-9-]+$|-Wno-maybe-uninitialized|-fasynchronous-unwind-tables)")
out = []
for entry in json.load(open(source)):
    path = entry["file"]
    rel = path[len(root) + 1:] if path.startswith(root + "/") else path
    if rel.startswith(("build", "fuzz/")) or not re.search(pattern, rel):
        continue
    args = shlex.split(entry["command"]) if "command" in entry else entry["arguments"]
    kept, skip = [], False
    for a in args:
        if skip:
            skip = False
            continue
        if a == "--param":
            skip = True
            continue
        if gcc_only.match(a):
            continue
        kept.append(a)
    out.append({"directory": entry["directory"], "file": path, "arguments": kept})
json.dump(out, open(target, "w"), indent=1)
print("iwyu.sh: %d translation units" % len(out), file=sys.stderr)
PY
nice -n 19 iwyu_tool -j 2 -p "$work" -- -Xiwyu --mapping_file="$here/scripts/iwyu.imp" -Xiwyu --cxx17ns \
    -Xiwyu --no_fwd_decls -Wno-unknown-warning-option 2>&1 | tee "$work/out.txt" || true  # iwyu exits non-zero by design
echo "iwyu.sh: files with findings:"
grep -E "^.* should (add|remove) these lines:$" "$work/out.txt" | sed 's/ should .*//' | sort -u | sed 's/^/  /' || true
