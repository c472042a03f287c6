#!/usr/bin/env python3
"""No #include runs upwards: each file of a layer includes only its own layer and the
layers below it, a plate backend only base, plate and its own folder.

The layers, lowest first, and the backends come from the command line, which
src/CMakeLists.txt fills from its lists GRAINDAMP_LAYERS and GRAINDAMP_BACKENDS (the one
place they are written):

    check_layers.py SOURCE_DIR --layers base plate dem io coupling app --backends fdtd fem modal

With --self-test it checks itself instead, on a small tree of its own: three includes that
run upwards found, three that do not left alone.

A layer is the folder src/LAYER/ (its subfolders included); a backend the top-level folder
BACKEND/. The backends sit beside the plate layer: they may include base and plate, and only
the app layer (a command that uses a backend's own extras, as `graindamp modes` does modal's)
may include them. Exit status 1, with every include that runs upwards, if any does.
"""

import argparse
import os
import re
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def owner(path, layers, backends):
    """The layer or backend a repository path belongs to, or None (tests, tools, generated)."""
    parts = path.split("/")
    if parts[0] == "src" and len(parts) > 2 and parts[1] in layers:
        return parts[1]
    if parts[0] in backends and len(parts) > 1:
        return parts[0]
    return None


def may_include(including, included, layers, backends):
    """Whether a file of `including` may include one of `included`."""
    if including == included:
        return True
    rank = {name: k for k, name in enumerate(layers)}
    if including in backends:
        return included in rank and rank[included] <= rank["plate"]
    if included in backends:
        return including == layers[-1]
    return rank[included] < rank[including]


def upward_includes(source_dir, layers, backends):
    found = []
    for top in ["src"] + backends:
        for folder, _, files in os.walk(os.path.join(source_dir, top)):
            for name in sorted(files):
                if not name.endswith((".h", ".cc")):
                    continue
                path = os.path.relpath(os.path.join(folder, name), source_dir).replace(os.sep, "/")
                including = owner(path, layers, backends)
                if including is None:
                    continue
                with open(os.path.join(source_dir, path), encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        match = INCLUDE.match(line)
                        included = owner(match.group(1), layers, backends) if match else None
                        if included and not may_include(including, included, layers, backends):
                            found.append(f"{path}:{number}: {including} includes {match.group(1)} "
                                         f"({included})")
    return found


def self_test():
    """The check on a tree whose upward includes are known."""
    files = {"src/base/a.h": "src/coupling/c.h",      # upwards
             "fdtd/x.cc": "src/dem/d.h",               # a backend above plate
             "src/plate/p.cc": "fdtd/x.h",             # a layer below app into a backend
             "src/coupling/c.cc": "src/base/a.h",      # downwards
             "src/app/z.cc": "modal/m.h",              # app into a backend
             "modal/m.cc": "src/plate/p.h"}            # a backend into plate
    layers, backends = ["base", "plate", "dem", "io", "coupling", "app"], ["fdtd", "modal"]
    with tempfile.TemporaryDirectory() as tree:
        for path, included in files.items():
            os.makedirs(os.path.dirname(os.path.join(tree, path)), exist_ok=True)
            with open(os.path.join(tree, path), "w") as f:
                f.write(f'#include <vector>\n#include "{included}"\n')
        found = sorted(line.split(":")[0] for line in upward_includes(tree, layers, backends))
    expected = ["fdtd/x.cc", "src/base/a.h", "src/plate/p.cc"]
    print(f"check_layers --self-test: found {found}, expected {expected}")
    return 0 if found == expected else 1


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("source_dir")
    parser.add_argument("--layers", nargs="+", required=True)
    parser.add_argument("--backends", nargs="+", required=True)
    options = parser.parse_args()
    if "plate" not in options.layers:
        sys.exit("check_layers: the layers must include 'plate', beside which the backends sit")
    found = upward_includes(options.source_dir, options.layers, options.backends)
    for line in found:
        print(line)
    print(f"check_layers: {len(found)} includes run upwards "
          f"(layers {' < '.join(options.layers)}; backends {', '.join(options.backends)} beside plate)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
