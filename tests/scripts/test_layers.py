#!/usr/bin/python3
"""Every `#include "FOLDER/..."` of src/ and ics/ is one docs/architecture.md allows.

The table under "## The layers" names, per layer, its folders and the layers
(or single folders) its files may include (the last column; other names,
such as Eigen or HDF5, are outside libraries). A file may include its own folder and
the folders of the layers listed. The static libraries link PUBLIC, so an
include outside the table can compile and link through another library's
dependencies; this check is what keeps the layers.

usage: test_layers.py VIRIAL_BINARY SOURCE_DIR (the binary is not used)
"""
import os
import re
import sys

SRC = sys.argv[2] if len(sys.argv) > 2 else sys.argv[1]
TABLE_PAGE = os.path.join(SRC, "docs", "architecture.md")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([A-Za-z0-9_]+)/')


def read_table(path):
    """{layer name: (folders, allowed layer or library names)} from the page."""
    layers = {}
    in_section = False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("## "):
                in_section = line.startswith("## The layers")
                continue
            if not in_section or not line.startswith("|"):
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) != 4:
                sys.exit(f"FAIL {path}: a row of the layer table does not have 4 cells: {line!r}")
            name, folders, _job, includes = cells
            if name in ("layer", "") or set(name) <= set("-: "):
                continue  # header and separator
            dirs = [d.rstrip("/") for d in re.findall(r"`([^`]+)`", folders)]
            if not dirs:
                sys.exit(f"FAIL {path}: layer '{name}' names no folder")
            layers[name] = (dirs, [x.strip() for x in includes.split(",") if x.strip()])
    if not layers:
        sys.exit(f"FAIL {path}: no layer table under '## The layers'")
    return layers


def include_name(folder):
    """The include prefix of a folder: src/sph -> sph, ics -> ics."""
    return folder[len("src/"):] if folder.startswith("src/") else folder


def main():
    layers = read_table(TABLE_PAGE)
    folder_of_prefix = {}
    for name, (dirs, _) in layers.items():
        for d in dirs:
            folder_of_prefix[include_name(d)] = d
    failures = []
    for name, (dirs, allowed) in layers.items():
        ok = {include_name(d) for d in dirs}
        for a in allowed:  # a layer's name, or one of its folders (e.g. gravity)
            if a in layers:
                ok |= {include_name(d) for d in layers[a][0]}
            elif a in folder_of_prefix:
                ok.add(a)
        for d in dirs:
            root = os.path.join(SRC, d)
            if not os.path.isdir(root):
                failures.append(f"layer '{name}': folder {d} does not exist")
                continue
            for dirpath, _, files in os.walk(root):
                for fn in sorted(files):
                    if not fn.endswith((".hpp", ".cpp", ".h")):
                        continue
                    path = os.path.join(dirpath, fn)
                    with open(path, encoding="utf-8") as f:
                        for k, line in enumerate(f, 1):
                            m = INCLUDE.match(line)
                            if not m or m.group(1) not in folder_of_prefix:
                                continue
                            if m.group(1) not in ok:
                                rel = os.path.relpath(path, SRC)
                                failures.append(
                                    f"{rel}:{k}: layer '{name}' includes {m.group(1)}/, which "
                                    f"docs/architecture.md does not allow (it may include: "
                                    f"{', '.join(allowed)})")
    # Every folder of src/ belongs to a layer.
    for entry in sorted(os.listdir(os.path.join(SRC, "src"))):
        if os.path.isdir(os.path.join(SRC, "src", entry)) and entry not in folder_of_prefix:
            failures.append(f"src/{entry} is in no row of the layer table of docs/architecture.md")
    for f in failures:
        print("FAIL " + f)
    if failures:
        print(f"{len(failures)} include(s) outside the layers")
        sys.exit(1)
    print(f"ok   every include of {sum(len(d) for d, _ in layers.values())} folders "
          f"is within docs/architecture.md's layers")


main()
