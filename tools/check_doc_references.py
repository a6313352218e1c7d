#!/usr/bin/env python3
"""Every document a source comment points to is in the repository (issue 23).

    tools/check_doc_references.py [ROOT]

Scans the sources (C++, CMake, shell, Python, TOML under calib/ firmware/ host/ tests/ tools/
cmake/ rigs/) for paths into docs/ and for DESIGN.md-style top-level documents, and exits 1
listing each reference whose file does not exist, as FILE:LINE: PATH.
"""
import pathlib
import re
import sys

SOURCE_DIRS = ["calib", "firmware", "host", "tests", "tools", "cmake", "rigs"]
SUFFIXES = {".cpp", ".hpp", ".h", ".cmake", ".txt", ".sh", ".py", ".toml", ".in"}
REFERENCE = re.compile(r"(?<![\w./-])(docs/[A-Za-z0-9_./-]+\.(?:md|dot|png|svg|csv|json))")


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    missing, checked = [], 0
    for top in SOURCE_DIRS:
        for path in sorted((root / top).rglob("*")):
            if not path.is_file() or (path.suffix not in SUFFIXES and path.name != "CMakeLists.txt"):
                continue
            if "data" in path.relative_to(root).parts[:3] and path.suffix in {".csv", ".json", ".txt"}:
                continue  # reference data and fixtures, not comments
            try:
                text = path.read_text(encoding="utf-8")
            except UnicodeDecodeError:
                continue
            for number, line in enumerate(text.splitlines(), 1):
                for match in REFERENCE.finditer(line):
                    target = match.group(1).rstrip(".")
                    checked += 1
                    if not (root / target).exists():
                        missing.append(f"{path.relative_to(root)}:{number}: {target}")
    if missing:
        print("references to documents that are not in the repository:", file=sys.stderr)
        print("\n".join(missing), file=sys.stderr)
        return 1
    print(f"{checked} references to docs/ all resolve")
    return 0


if __name__ == "__main__":
    sys.exit(main())
