#!/usr/bin/env python3
"""Fails when a dependency points the wrong way.

  layering_test.py SOURCE_DIR CORE_LIBRARY RENDER_LIBRARY [GL_LIBRARY]

Includes are relative to the repository's root. The core (src/ minus
src/cli) never includes render/, and within src/ a folder includes only
itself and the layers before it:

  base <- model <- sim <- control/{p,cec,gpi} <- scenario
       <- {run, sweep, snapshot} <- cli

(the three controllers and run, sweep and snapshot are side by side: none
includes another). render/ reads the core but never obtains a controller's
solution itself, and render/gl/ (the optional OpenGL library on top of
render/) is included by nothing else in render/: the rest reaches the 3D
view through render/animation/view3d.h. And the core defines every symbol
it uses: nothing it needs may be defined only in the render library, nor
anything render/ needs only in the GL library (checked with nm).
"""
import os
import re
import subprocess
import sys

LAYERS = [
    ("src/base",),
    ("src/model",),
    ("src/sim",),
    ("src/control/p", "src/control/cec", "src/control/gpi"),
    ("src/scenario",),
    ("src/run", "src/sweep", "src/snapshot"),
    ("src/cli",),
]

# render/ may not include these: they solve or run controllers.
RENDER_FORBIDDEN = ("src/scenario/gpi_job.h", "src/scenario/controllers.h",
                    "src/cli/")

# Known to point the wrong way, each with the work that removes it. A
# listed include that is gone fails too, so the list only shrinks.
KNOWN = set()

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def folder_of(path):
    for rank, group in enumerate(LAYERS):
        for folder in group:
            if path.startswith(folder + "/"):
                return rank, folder
    return None, None


def main():
    root, core_library, render_library = sys.argv[1:4]
    gl_library = sys.argv[4] if len(sys.argv) > 4 else None
    problems = []
    seen_known = set()
    checked = 0
    for top in ("src", "render", "tests", "bench"):
        for directory, _, names in os.walk(os.path.join(root, top)):
            for name in sorted(names):
                if not re.search(r"\.(h|cc|cc\.in)$", name):
                    continue
                path = os.path.relpath(os.path.join(directory, name), root)
                with open(os.path.join(root, path), encoding="utf-8") as f:
                    text = f.read()
                checked += 1
                rank, folder = folder_of(path)
                for target in INCLUDE.findall(text):
                    if not os.path.exists(os.path.join(root, target)):
                        problems.append(f"{path}: includes \"{target}\", which is "
                                        "not a path from the repository's root")
                        continue
                    if top in ("tests", "bench"):
                        continue  # tests and benchmarks may use anything
                    if (path, target) in KNOWN:
                        seen_known.add((path, target))
                        continue
                    if path.startswith("render/"):
                        if target.startswith(RENDER_FORBIDDEN):
                            problems.append(f"{path}: render/ includes {target}")
                        if (target.startswith("render/gl/") and
                                not path.startswith("render/gl/")):
                            problems.append(f"{path}: includes {target} of the "
                                            "optional GL library")
                        continue
                    if target.startswith("render/"):
                        if folder != "src/cli":
                            problems.append(f"{path}: the core includes {target}")
                        continue
                    target_rank, target_folder = folder_of(target)
                    if target_rank is None or target_folder == folder:
                        continue
                    if target_rank >= rank:
                        problems.append(
                            f"{path}: {folder} includes {target} "
                            f"({target_folder} is not a layer before it)")
    for path, target in sorted(KNOWN - seen_known):
        problems.append(f"{path} no longer includes {target}: take it off "
                        "KNOWN in tests/layering_test.py")

    def symbols(library, *flags):
        out = subprocess.run(["nm", "--format=posix", *flags, library],
                             check=True, capture_output=True, text=True).stdout
        return {line.split()[0] for line in out.splitlines()
                if line and not line.endswith(":") and len(line.split()) >= 2}

    core_defined = symbols(core_library, "--defined-only")
    core_undefined = symbols(core_library, "--undefined-only")
    render_defined = symbols(render_library, "--defined-only")
    for symbol in sorted((core_undefined - core_defined) & render_defined):
        problems.append(f"the core uses {symbol}, defined only in render/")
    if gl_library:
        render_undefined = symbols(render_library, "--undefined-only")
        gl_defined = symbols(gl_library, "--defined-only")
        for symbol in sorted((render_undefined - render_defined) & gl_defined):
            problems.append(f"render/ uses {symbol}, defined only in the GL "
                            "library")

    for problem in problems:
        print(problem)
    print(f"layering_test: {checked} files, {len(core_undefined)} undefined "
          f"core symbols checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
