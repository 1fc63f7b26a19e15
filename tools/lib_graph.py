#!/usr/bin/env python3
"""The library-level dependency graph of ppc, from the CMake targets and the #includes.

  tools/lib_graph.py [--root DIR] [--dot] [--check]

Reads every CMakeLists.txt (ppc_add_library / ppc_add_executable with their PUBLIC_LINK_LIBS,
PRIVATE_LINK_LIBS and LINK_LIBS) and prints each ppc target with the ppc targets it links, grouped
by floor: core/ (the libraries), then the executables' folders datagen/, train/, eval/. With
--dot it prints Graphviz instead. With --check it exits 1, naming each offence, if
  - a library of one executable's folder links a library of another executable's folder, or
  - a core/ library links a library of an executable's folder, or
  - a source file includes a header of another executable's folder (or core/ one of any),
so datagen, train and eval stay side by side on one floor above core. The harnesses, tests/ and
fuzz/, stand above every floor and may link any library.
"""
import argparse
import os
import re
import sys

EXE_DIRS = ("datagen", "train", "eval")
CALL = re.compile(r"\b(ppc_add_library|ppc_add_executable|add_library)\s*\(([^)]*)\)", re.S)
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def floor_of(path):
    """'core', 'datagen', 'train', 'eval' or None for a path relative to the root."""
    top = path.split("/", 1)[0]
    return top if top in ("core",) + EXE_DIRS else None


def read_targets(root):
    targets = {}  # name -> (folder, [linked names])
    for folder, _, files in os.walk(root):
        rel = os.path.relpath(folder, root)
        if rel.startswith(("build", ".git", "tests", "fuzz")) or "CMakeLists.txt" not in files:
            continue
        text = open(os.path.join(folder, "CMakeLists.txt")).read()
        text = re.sub(r"#.*", "", text)
        for kind, body in CALL.findall(text):
            words = body.split()
            if not words:
                continue
            name = words[0]
            if kind == "add_library" and "INTERFACE" in words:
                continue  # an aggregate (ppc_core), not a library of its own
            links = [w for w in words[1:] if w.startswith("ppc_") and not w.startswith("ppc::")]
            targets[name] = (rel.replace(os.sep, "/"), links)
    return targets


def check_includes(root):
    problems = []
    for top in ("core",) + EXE_DIRS:
        for folder, _, files in os.walk(os.path.join(root, top)):
            for f in files:
                if not f.endswith((".h", ".cc")):
                    continue
                path = os.path.join(folder, f)
                rel = os.path.relpath(path, root).replace(os.sep, "/")
                for inc in INCLUDE.findall(open(path, errors="replace").read()):
                    other = floor_of(inc)
                    if other in EXE_DIRS and other != top:
                        problems.append(f"{rel}: includes {inc} ({other}/ is another executable's folder)")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    ap.add_argument("--dot", action="store_true", help="print Graphviz dot")
    ap.add_argument("--check", action="store_true", help="exit 1 if the executables are not side by side")
    args = ap.parse_args()
    root = os.path.abspath(args.root)
    targets = read_targets(root)
    floor = {name: floor_of(folder) or folder for name, (folder, _) in targets.items()}
    if args.dot:
        print("digraph ppc {\n  rankdir=BT;")
        for top in ("core",) + EXE_DIRS:
            print(f'  subgraph "cluster_{top}" {{ label="{top}/";')
            for name in sorted(n for n in targets if floor[n] == top):
                print(f'    "{name}";')
            print("  }")
        for name, (_, links) in sorted(targets.items()):
            for l in links:
                if l in targets:
                    print(f'  "{name}" -> "{l}";')
        print("}")
    else:
        for top in ("core",) + EXE_DIRS:
            names = sorted(n for n in targets if floor[n] == top)
            print(f"{top}/")
            for name in names:
                links = [l for l in targets[name][1] if l in targets]
                print(f"  {name:<22} -> {', '.join(links) if links else '-'}")
    problems = []
    for name, (folder, links) in sorted(targets.items()):
        mine = floor[name]
        for l in links:
            other = floor.get(l)
            if other in EXE_DIRS and other != mine:
                problems.append(f"{folder}/CMakeLists.txt: {name} ({mine}/) links {l} ({other}/)")
    problems += check_includes(root)
    if args.check:
        for p in problems:
            print("error: " + p, file=sys.stderr)
        if problems:
            return 1
        print(f"ok: {len(targets)} targets; datagen/, train/ and eval/ link and include only core/ and their own")
    return 0


if __name__ == "__main__":
    sys.exit(main())
