#!/usr/bin/env python3
# SPDX-License-Identifier: AGPL-3.0-or-later
"""Checks the one-way layering of core/ (docs/ARCHITECTURE.md): every area (folder = namespace)
belongs to one library target; an area includes only areas of its own target or of a target
below it; the areas' include graph has no cycle; nothing in core includes Qt.
Usage: check_layers.py REPO_ROOT. Exits 1 and names every offending #include."""
import re
import sys
from pathlib import Path

# target -> (rank, areas); a target may use targets of lower rank, and "codec" is below all.
TARGETS = {
    "codec": (0, {"grid", "wavelet", "oracle", "codec", "compress", "stream", "constraint", "util"}),
    "io": (1, {"io"}),
    "geometry": (1, {"mesh", "implicit", "parametric"}),
    "net": (2, {"net"}),
    "app": (3, {"app"}),
}
AREA_TARGET = {a: t for t, (_, areas) in TARGETS.items() for a in areas}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def area_of(path: Path, core: Path) -> str:
    rel = path.relative_to(core)
    return rel.parts[1] if rel.parts[0] == "src" else rel.parts[2]


def main() -> int:
    core = Path(sys.argv[1]) / "core"
    errors, graph = [], {}
    files = [p for p in core.rglob("*") if p.suffix in (".hpp", ".cpp")]
    for f in files:
        rel = f.relative_to(core)
        if len(rel.parts) < 3 or (rel.parts[0] == "include" and len(rel.parts) < 4):
            continue  # splinewave/error.hpp: shared by every area
        area = area_of(f, core)
        if area not in AREA_TARGET:
            errors.append(f"{rel}: area '{area}' belongs to no target (add it to core/CMakeLists.txt and this script)")
            continue
        for n, line in enumerate(f.read_text(encoding="utf-8").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            inc = m.group(1)
            if inc.startswith("Q") or inc.startswith("qt"):
                errors.append(f"{rel}:{n}: core includes Qt ({inc})")
            mm = re.match(r"splinewave/([a-z_]+)/", inc)
            if not mm or mm.group(1) == area:
                continue
            dep = mm.group(1)
            graph.setdefault(area, set()).add(dep)
            t, d = AREA_TARGET[area], AREA_TARGET.get(dep)
            if d is None:
                errors.append(f"{rel}:{n}: includes unknown area '{dep}'")
            elif d != t and not (TARGETS[d][0] < TARGETS[t][0] or d == "codec"):
                errors.append(f"{rel}:{n}: area '{area}' (target {t}) must not include '{dep}' (target {d})")
    # cycles between areas
    state = {}

    def visit(a, stack):
        state[a] = 1
        for b in sorted(graph.get(a, ())):
            if state.get(b) == 1:
                errors.append("include cycle: " + " -> ".join(stack[stack.index(b):] + [b]) if b in stack else b)
            elif not state.get(b):
                visit(b, stack + [b])
        state[a] = 2

    for a in sorted(graph):
        if not state.get(a):
            visit(a, [a])
    for e in errors:
        print(e)
    print(f"layering: {len(files)} files, {len(graph)} areas with dependencies, {len(errors)} problems")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
