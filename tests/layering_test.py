#!/usr/bin/env python3
"""The house's floors hold: core (the engine) and tables (records, tables, statistics) at the
bottom know nothing of each other or of anything above; studies nothing of analysis or cli;
analysis nothing of studies (it reads outputs) or cli; nothing includes cli. Includes are by
bare name, so each name is looked up in the folder that holds it. Usage: layering_test.py REPO_ROOT"""
import pathlib
import re
import sys

PARTS = ["core", "tables", "studies", "analysis", "cli"]  # bottom to top (core and tables side by side)
root = pathlib.Path(sys.argv[1])
owner = {}
for part in PARTS:
    for f in (root / part).glob("*.hpp"):
        owner.setdefault(f.name, part)
failures = []
for part in PARTS:
    for f in sorted((root / part).glob("*.[ch]pp")):
        rel = f"{part}/{f.name}"
        for m in re.finditer(r'^#include "([^"]+)"', f.read_text(), re.M):
            name = pathlib.Path(m.group(1)).name
            target = owner.get(name)
            if target is None or target == part:
                continue
            if part == "core" and target == "tables" or part == "tables" and target == "core":
                failures.append(f"{rel} includes {name} of {target}/: core and tables know nothing of each other")
            elif PARTS.index(target) > PARTS.index(part) or target == "cli":
                failures.append(f"{rel} includes {name} of {target}/, a higher part")
            elif part == "analysis" and target == "studies":
                failures.append(f"{rel} includes {name} of studies/: analysis reads outputs, not the runner")
print("\n".join(failures) or f"layering holds: {', '.join(PARTS)} (bottom to top)")
sys.exit(1 if failures else 0)
