#!/usr/bin/env python3
"""Fails when an #include crosses a forbidden module boundary (../shared/DESIGN.md, "Dependency
direction"). Prints one line per violation, `file:line: "include": rule`, and exits 1; prints
`module-direction: OK (N files)` and exits 0 when there is none.

Only C/C++ sources are scanned. GLSL includes resolve against -I shaders/ and stay there.
"""

import argparse
import os
import re
import sys
from pathlib import Path

# The rules, in order; the first row whose `files` pattern matches a file applies to it.
#   allow: what the file may include from the project (paths from the repository root). Includes
#          outside the project (system and third-party headers) are not constrained by it.
#   deny:  what the file may never include, project or not. Angle includes are only collected
#          for <CLI/...>, so that is the only third-party header a deny can name.
# "*" matches within one path component, "**" across components; "{own}" is the file's own
# header (passes/x_pass.cpp -> passes/x_pass.h).
EVERYTHING = "**"
RULES = [
    dict(files="geometry/**", allow=["geometry/**"], deny=[],
         why="geometry/ may include only geometry/** (no Vulkan, no engine)"),
    dict(files="engine/**", allow=["engine/**", "shaders/shader_registry.h"], deny=[],
         why="engine/ may include only engine/** and shaders/shader_registry.h"),
    # The frame library; passes/* below covers only the files directly in passes/.
    dict(files="passes/frame/**",
         allow=["engine/**", "passes/**", "shaders/**", "geometry/**", "assets/**"],
         deny=["tools/**", "<CLI/**>"],
         why="the frame library has no CLI code: it may include engine/, passes/, shaders/, "
             "geometry/, assets/, never tools/ or <CLI/...>"),
    # Code shared by passes belongs in engine/ or a shader include, so no file directly in
    # passes/ (pass or helper) may include another one.
    dict(files="passes/*", allow=["engine/**", "shaders/**", "{own}"], deny=[],
         why="a pass may include engine/**, shaders/** and its own header only; "
             "passes never include each other or passes/frame/"),
    dict(files="tools/**", allow=[EVERYTHING], deny=["tests/**"],
         why="tools/ may include anything but tests/**"),
    dict(files="python/**",
         allow=["python/**", "geometry/**", "engine/**", "passes/**", "assets/**"], deny=[],
         why="python/ may include geometry/, engine/, passes/, assets/, never tools/"),
    dict(files="examples/**",
         allow=["examples/**", "geometry/**", "engine/**", "passes/**", "assets/**"], deny=[],
         why="examples/ may include geometry/, engine/, passes/, assets/, never tools/"),
    dict(files="assets/**", allow=["assets/**", "engine/core/**"], deny=[],
         why="assets/ may include nothing from the project but engine/core/**"),
    dict(files="tests/**", allow=[EVERYTHING], deny=[], why="tests/ may include anything"),
    # shaders/ (shader_registry.h) and any folder the rows above do not name, e.g. a new
    # passes/<sub>/: nothing depends on tools/ or tests/.
    dict(files=EVERYTHING, allow=[EVERYTHING], deny=["tools/**", "tests/**"],
         why="nothing outside tools/ and tests/ may include tools/** or tests/**"),
]

SCANNED = ["geometry", "engine", "passes", "tools", "python", "examples", "assets", "shaders",
           "tests"]
# An include whose first component is one of these is a project include.
PROJECT = set(SCANNED)
SOURCE_SUFFIXES = {".h", ".hh", ".hpp", ".hxx", ".inl", ".ipp", ".c", ".cc", ".cpp", ".cxx"}
INCLUDE = re.compile(r'^\s*#\s*include\s*(?:"([^"]+)"|<(CLI/[^>]+)>)')


def glob_regex(pattern):
    out = ""
    for part in re.split(r"(\*\*|\*)", pattern):
        out += {"**": ".*", "*": "[^/]*"}.get(part, re.escape(part))
    return re.compile(out + r"\Z")


for rule in RULES:
    rule["files_re"] = glob_regex(rule["files"])


def matches(patterns, target, own):
    return any(target == own if p == "{own}" else glob_regex(p).match(target) for p in patterns)


def resolve(root, rel_file, text):
    """Where a quoted include points, from the repository root: like the compiler, the including
    file's folder first ("io_test_support.h", "../x.h"), then the root."""
    local = os.path.normpath(os.path.join(os.path.dirname(rel_file), text))
    if not local.startswith("..") and (root / local).is_file():
        return Path(local).as_posix()
    return Path(os.path.normpath(text)).as_posix()


def check_file(root, rel_file):
    rule = next(r for r in RULES if r["files_re"].match(rel_file))
    own = Path(rel_file).with_suffix(".h").as_posix()
    found = []
    with open(root / rel_file, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            if m.group(1) is not None:
                shown, target = f'"{m.group(1)}"', resolve(root, rel_file, m.group(1))
                via = "" if target == m.group(1) else f" (= {target})"
            else:
                shown = target = f"<{m.group(2)}>"
                via = ""
            in_project = target.split("/", 1)[0] in PROJECT
            if matches(rule["deny"], target, own) or (
                    in_project and not matches(rule["allow"], target, own)):
                found.append(f"{rel_file}:{number}: {shown}{via}: {rule['why']}")
    return found


def main():
    default_root = Path(__file__).resolve().parent.parent
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=Path, default=default_root,
                        help="repository root (default: %(default)s)")
    root = parser.parse_args().root.resolve()
    if not root.is_dir():
        parser.error(f"--root {root}: not a directory")

    files = sorted(
        path.relative_to(root).as_posix()
        for top in SCANNED if (root / top).is_dir()
        for path in (root / top).rglob("*")
        if path.suffix in SOURCE_SUFFIXES and path.is_file())
    violations = [v for rel in files for v in check_file(root, rel)]
    for v in violations:
        print(v)
    if violations:
        plural = "" if len(violations) == 1 else "s"
        print(f"module-direction: FAILED ({len(violations)} violation{plural} in {len(files)} files)")
        return 1
    print(f"module-direction: OK ({len(files)} files)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
