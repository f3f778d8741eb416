#!/usr/bin/env python3
"""The house's floors hold: core (the engine) and tables (records, tables, statistics) at the
bottom know nothing of each other or of anything above; studies nothing of analysis or cli;
analysis nothing of studies (it reads outputs) or cli; nothing includes cli. Every include of
the project's own headers is rooted at its part ("core/world.hpp"), so the part an include
reaches is written in it; a bare name that is one of the project's headers is refused too. Each
part's code lives in its own namespace, regolith::<part> (or one nested in it).
Usage: layering_test.py REPO_ROOT"""
import pathlib
import re
import sys

PARTS = ["core", "tables", "studies", "analysis", "cli"]  # bottom to top (core and tables side by side)
GENERATED = {"git_info.hpp"}  # written into the build tree by CMake
root = pathlib.Path(sys.argv[1])
headers = {f.name for part in PARTS for f in (root / part).glob("*.hpp")}
headers |= {f.name for f in (root / "tests").rglob("*.hpp")}


def check(rel, part, text, failures):
    for m in re.finditer(r'^#include "([^"]+)"', text, re.M):
        path = m.group(1)
        first, _, rest = path.partition("/")
        if not rest:
            if path in headers and path not in GENERATED:
                failures.append(f'{rel} includes "{path}": the project\'s includes are rooted at their part')
            continue
        target = first
        if target == "tests":
            if part != "tests":
                failures.append(f"{rel} includes {path}: only tests include the tests' helpers")
            continue
        if target not in PARTS:
            failures.append(f'{rel} includes "{path}", in no part of the house')
            continue
        if not (root / path).is_file():
            failures.append(f'{rel} includes "{path}", which does not exist')
            continue
        if part == "tests" or target == part:
            continue
        if {part, target} == {"core", "tables"}:
            failures.append(f"{rel} includes {path}: core and tables know nothing of each other")
        elif PARTS.index(target) > PARTS.index(part) or target == "cli":
            failures.append(f"{rel} includes {path} of {target}/, a higher part")
        elif part == "analysis" and target == "studies":
            failures.append(f"{rel} includes {path} of studies/: analysis reads outputs, not the runner")


def check_namespaces(rel, part, text, failures):
    for m in re.finditer(r"^namespace (regolith[\w:]*) \{", text, re.M):
        ns = m.group(1)
        if ns != f"regolith::{part}" and not ns.startswith(f"regolith::{part}::"):
            failures.append(f"{rel} opens namespace {ns}: the code of {part}/ lives in regolith::{part}")


failures = []
for part in PARTS:
    for f in sorted((root / part).glob("*.[ch]pp")) + sorted((root / part).glob("*.in")):
        check(f"{part}/{f.name}", part, f.read_text(), failures)
        check_namespaces(f"{part}/{f.name}", part, f.read_text(), failures)
for f in sorted((root / "tests").rglob("*.[ch]pp")):
    check(str(f.relative_to(root)), "tests", f.read_text(), failures)
print("\n".join(failures) or f"layering holds: {', '.join(PARTS)} (bottom to top), every include rooted, a namespace per part")
sys.exit(1 if failures else 0)
