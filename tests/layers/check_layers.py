#!/usr/bin/env python3
"""No library includes a header of a library it does not link.

The libraries are built in the order libraries/CMakeLists.txt lists them, and each links only the
ones its CMakeLists.txt names (DEPENDS, PRIVATE_DEPENDS: Shizuku::<name>) and what those link. An
`#include "<library>/..."` of any other library is an upward (or sideways) dependency: the code
would compile against headers whose library it cannot count on. This check reads the order, the
declared links and every include of every source under libraries/, and names each offending
file and line. `--self-test` runs it on a small tree with one such include and expects it found.
"""
import pathlib
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s*"([A-Za-z0-9_]+)/')
LINK = re.compile(r"Shizuku::([A-Za-z0-9_]+)")


def library_order(root: pathlib.Path) -> list:
    text = (root / "CMakeLists.txt").read_text()
    m = re.search(r"foreach\(lib ([^)]*)\)", text)
    if not m:
        raise SystemExit(f"{root / 'CMakeLists.txt'}: no 'foreach(lib ...)' list of libraries")
    return m.group(1).split()


def declared_links(root: pathlib.Path, lib: str) -> set:
    cmake = root / lib / "CMakeLists.txt"
    return set(LINK.findall(cmake.read_text())) if cmake.exists() else set()


def check(root: pathlib.Path) -> list:
    order = library_order(root)
    position = {lib: k for k, lib in enumerate(order)}
    problems = []
    reach = {}
    for lib in order:
        direct = declared_links(root, lib)
        for dep in sorted(direct):
            if dep not in position:
                problems.append(f"{root / lib / 'CMakeLists.txt'}: links Shizuku::{dep}, which is no library folder")
            elif position[dep] >= position[lib]:
                problems.append(f"{root / lib / 'CMakeLists.txt'}: links Shizuku::{dep}, built after it")
        closure = set()
        for dep in direct:
            closure |= {dep} | reach.get(dep, set())
        reach[lib] = closure
    for lib in order:
        for source in sorted((root / lib).rglob("*")):
            if source.suffix not in (".hpp", ".cpp", ".h"):
                continue
            for number, line in enumerate(source.read_text(errors="replace").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                used = m.group(1)
                if used in position and used != lib and used not in reach[lib]:
                    problems.append(f"{source}:{number}: '{lib}' includes \"{used}/...\" but does not link "
                                    f"Shizuku::{used} (it links: {', '.join(sorted(reach[lib])) or 'nothing'})")
    return problems


def self_test() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        root = pathlib.Path(tmp)
        (root / "CMakeLists.txt").write_text("foreach(lib core sph physics formulations)\nendforeach()\n")
        for lib, links in {"core": "", "sph": "Shizuku::core", "physics": "Shizuku::sph",
                           "formulations": "Shizuku::sph"}.items():
            (root / lib).mkdir()
            (root / lib / "CMakeLists.txt").write_text(f"shizuku_library(X DEPENDS {links})\n")
        (root / "physics" / "Good.cpp").write_text('#include "sph/PairLoop.hpp"\n#include "core/Log.hpp"\n')
        (root / "physics" / "Bad.cpp").write_text('#include "sph/PairLoop.hpp"\n#include "formulations/F.hpp"\n')
        found = check(root)
        if len(found) != 1 or "Bad.cpp:2" not in found[0]:
            raise SystemExit(f"self-test: expected one finding in Bad.cpp:2, got {found}")


def main() -> None:
    if len(sys.argv) != 2:
        raise SystemExit("usage: check_layers.py LIBRARIES_DIR")
    self_test()
    problems = check(pathlib.Path(sys.argv[1]))
    for p in problems:
        print(p)
    if problems:
        raise SystemExit(f"{len(problems)} upward or undeclared dependencies")
    print("layers ok: every include is of the library itself or one it links")


if __name__ == "__main__":
    main()
